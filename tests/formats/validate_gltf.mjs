// Validate GLB files with the Khronos glTF-Validator; print one JSON report summary per file.
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
const require = createRequire(import.meta.url);
const validator = require("gltf-validator");
const out = [];
for (const path of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), { maxIssues: 50 });
  out.push({ path, errors: report.issues.numErrors, warnings: report.issues.numWarnings,
             infos: report.issues.numInfos, messages: report.issues.messages });
}
console.log(JSON.stringify(out));
