// nutate tests — opens an exported page in headless Chromium (Debian's chromium, driven by
// puppeteer-core) from file:// with the network off, and writes what it saw for the shell test
// to check: console messages (an error fails here), and for each page OUT/STEM/state.json
// (state() at #t=T) and two screenshots: OUT/STEM/page.png (with the overlay) and
// OUT/STEM/clean.png (#overlay=0: the 3-D view alone). One browser for all the pages.
//   node tests/export/browser.mjs T WIDTH HEIGHT OUT_DIR PAGE.html[#pane=I]...
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';

const require = createRequire(path.join(process.env.NUTATE_SOURCE_DIR || process.cwd(), 'package.json'));
const puppeteer = require('puppeteer-core');

const [t, width, height, out, ...pages] = process.argv.slice(2);
const chromium = process.env.NUTATE_CHROMIUM || '/usr/bin/chromium';
const profile = await mkdtemp(path.join(os.tmpdir(), 'nutate-chromium-'));
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  userDataDir: profile,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    `--window-size=${width},${height}`],
});
const messages = [];
let failed = false;
try {
  const page = await browser.newPage();
  await page.setViewport({ width: Number(width), height: Number(height), deviceScaleFactor: 1 });
  page.on('console', (m) => messages.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => messages.push(`requestfailed: ${r.url()}`));
  // Anything but the page itself and its own blob: modules is a fetch the page must not make.
  await page.setRequestInterception(true);
  let url = '';
  page.on('request', (r) => {
    const u = r.url();
    if (u.startsWith(url) || u === 'about:blank' || u.startsWith('blob:') || u.startsWith('data:')) r.continue();
    else { messages.push(`error: fetched ${u}`); r.abort(); }
  });
  const shot = async (hash, file) => {
    await page.goto('about:blank');  /* a fresh load: a changed fragment alone would not reload */
    await page.goto(`${url}#${hash}`, { waitUntil: 'load' });
    await page.waitForFunction('window.nutate && window.nutate.ready', { timeout: 60000 });
    await page.evaluate((tt) => window.nutate.seek(tt), Number(t));
    await page.screenshot({ path: file });
    return page.evaluate(() => window.nutate.state());
  };
  for (const arg of pages) {
    const [p, extra] = arg.split('#');  /* PAGE.html#pane=1: more of the fragment */
    url = 'file://' + path.resolve(p);
    const dir = path.join(out, path.basename(p, '.html'));
    await mkdir(dir, { recursive: true });
    const more = extra ? `&${extra}` : '';
    const state = await shot(`t=${t}${more}`, path.join(dir, 'page.png'));
    await shot(`t=${t}&overlay=0${more}`, path.join(dir, 'clean.png'));
    await writeFile(path.join(dir, 'state.json'), JSON.stringify(state, null, 1) + '\n');
    console.log(`${p}: state at t=${t}: ${JSON.stringify(state)}`);
  }
} catch (e) {
  messages.push(`error: ${e.message}`);
} finally {
  await browser.close();
  await rm(profile, { recursive: true, force: true });
}
for (const m of messages) {
  console.log(`console ${m}`);
  if (/^(error|pageerror|requestfailed)/.test(m)) failed = true;
}
await writeFile(path.join(out, 'console.txt'), messages.join('\n') + (messages.length ? '\n' : ''));
process.exit(failed ? 1 : 0);
