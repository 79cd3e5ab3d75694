// nutate — opens a `nutate compare --report` page in Debian's headless Chromium through the
// DevTools protocol (puppeteer-core, pinned by the repository's package-lock.json) and checks
// it as a reader would see it. Run by tests/test_compare_report_browser.sh:
//   node tests/compare_report_browser.js REPORT/index.html SCREENSHOT.png PROFILE_DIR
// Prints "ok   ..." / "FAILED: ..." lines; exit 1 if any check failed.
'use strict';
const path = require('path');
const puppeteer = require('puppeteer-core');

const [page_file, shot, profile] = process.argv.slice(2);
let failed = 0;
const check = (cond, what) => {
  console.log(cond ? `ok   ${what}` : `FAILED: ${what}`);
  if (!cond) failed = 1;
};

(async () => {
  const browser = await puppeteer.launch({
    executablePath: '/usr/bin/chromium',
    headless: true,
    userDataDir: profile,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           `--user-data-dir=${profile}`],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 900 });
    const errors = [], requests = [], failures = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('request', (r) => requests.push(r.url()));
    page.on('requestfailed', (r) => failures.push(r.url()));
    const url = 'file://' + path.resolve(page_file);
    await page.goto(url, { waitUntil: 'load', timeout: 30000 });

    const imgs = await page.$$eval('img', (l) => l.map((i) => ({ src: i.getAttribute('src'),
      ok: i.complete && i.naturalWidth > 0, w: i.naturalWidth })));
    const broken = imgs.filter((i) => !i.ok).map((i) => i.src);
    check(imgs.length >= 8 && broken.length === 0,
          `every image has loaded: ${imgs.length} images, naturalWidth > 0${broken.length ? '; broken: ' + broken : ''}`);
    const order = await page.$$eval('section.pair', (l) => l.map((s) => s.dataset.status));
    const firstPass = order.indexOf('pass');
    check(order.length >= 2 && order[0] !== 'pass' && firstPass > 0 && order.slice(firstPass).every((s) => s === 'pass'),
          `the failed pairs are listed first: ${order.join(' ')}`);
    const heading = await page.$eval('section.pair h2', (h) => h.textContent);
    check(/^FAIL/.test(heading), `the first heading reads "${heading}"`);
    const foreign = requests.filter((u) => !u.startsWith('file://'));
    check(foreign.length === 0 && failures.length === 0,
          `${requests.length} requests, all file://, none failed${foreign.concat(failures).join(' ')}`);

    // Zoom to single pixels: 8x makes each image 8 times its natural width.
    const zoomed = await page.evaluate(() => {
      const sec = document.querySelector('section.pair');
      const sel = sec.querySelector('select.zoom');
      sel.value = '8';
      sel.dispatchEvent(new Event('change'));
      const img = sec.querySelector('.frame img');
      return [img.getBoundingClientRect().width, img.naturalWidth];
    });
    check(Math.abs(zoomed[0] - 8 * zoomed[1]) < 1, `zoom 8x: ${zoomed[0]} px wide for ${zoomed[1]} px`);
    // The slider uncovers actual over expected; blink hides and shows it.
    const slid = await page.evaluate(() => {
      const sec = document.querySelector('section.pair');
      const s = sec.querySelector('input.slider');
      s.value = '20';
      s.dispatchEvent(new Event('input'));
      return sec.querySelector('.stack img.top').style.clipPath;
    });
    check(/inset\(0(px)? 0(px)? 0(px)? 20%\)/.test(slid), `slider at 20: the actual image is clipped to ${slid}`);
    const vis = await page.evaluate(() => new Promise((resolve) => {
      const sec = document.querySelector('section.pair');
      const top = sec.querySelector('.stack img.top');
      const seen = new Set();
      sec.querySelector('button.blink').click();
      const t = setInterval(() => seen.add(top.style.visibility || 'visible'), 50);
      setTimeout(() => { clearInterval(t); sec.querySelector('button.blink').click(); resolve([...seen].sort()); }, 1300);
    }));
    check(vis.join() === 'hidden,visible', `blink swaps expected and actual: ${vis}`);
    await page.evaluate(() => {
      const sel = document.querySelector('section.pair select.zoom');
      sel.value = '1';
      sel.dispatchEvent(new Event('change'));
      const s = document.querySelector('section.pair input.slider');
      s.value = '50';
      s.dispatchEvent(new Event('input'));
    });
    await page.screenshot({ path: shot, fullPage: true });
    check(errors.length === 0, `the console shows no error${errors.length ? ': ' + errors.join(' | ') : ''}`);
  } finally {
    await browser.close();
  }
  process.exit(failed);
})().catch((e) => { console.log(`FAILED: ${e && e.stack ? e.stack : e}`); process.exit(1); });
