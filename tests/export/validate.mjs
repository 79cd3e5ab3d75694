// nutate tests — runs the Khronos glTF-Validator (npm gltf-validator, pinned in package.json)
// on each file named and prints its report's counts and messages; exits 1 when any file has
// an error or a warning (infos and hints are listed, not counted against it).
//   node tests/export/validate.mjs run.glb [more.gltf ...]
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(path.join(process.env.NUTATE_SOURCE_DIR || process.cwd(), 'package.json'));
const validator = require('gltf-validator');

let bad = 0;
for (const file of process.argv.slice(2)) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 200,
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}: nutate writes none`)),
  });
  const i = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}: ${i.numErrors} errors, ${i.numWarnings} warnings, ` +
    `${i.numInfos} infos, ${i.numHints} hints; ${report.info ? `${report.info.totalVertexCount} vertices, ` +
    `${report.info.animationCount} animation(s), ${report.info.drawCallCount} draw calls` : ''}`);
  for (const m of i.messages) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer || ''}: ${m.message}`);
  if (i.numErrors > 0 || i.numWarnings > 0) bad++;
}
process.exit(bad ? 1 : 0);
