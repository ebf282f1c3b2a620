// node scripts/gltf-validate.js FILE.glb... : runs Khronos' glTF-Validator (npm gltf-validator, installed by
// scripts/setup.sh into build/tools; NODE_PATH=build/tools/node_modules) and prints one summary line per file
// ("FILE: N errors, N warnings, N infos, N hints") and every message. Exit 1 on any error or warning.
const fs = require('fs');
const validator = require('gltf-validator');
(async () => {
  let failed = 0;
  for (const file of process.argv.slice(2)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {maxIssues: 100});
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (i.numErrors > 0 || i.numWarnings > 0) failed = 1;
  }
  process.exit(failed);
})();
