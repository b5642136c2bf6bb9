// Validate a .glb with the Khronos glTF validator; prints its report's counts and messages as JSON.
const fs = require("fs");
const validator = require("gltf-validator");
const data = new Uint8Array(fs.readFileSync(process.argv[2]));
validator.validateBytes(data, { maxIssues: 200 }).then((report) => {
  const m = report.issues.messages.map((x) => ({ severity: x.severity, code: x.code, pointer: x.pointer || "", message: x.message }));
  console.log(JSON.stringify({ errors: report.issues.numErrors, warnings: report.issues.numWarnings,
    infos: report.issues.numInfos, hints: report.issues.numHints, messages: m }));
}).catch((e) => { console.error(String(e)); process.exit(2); });
