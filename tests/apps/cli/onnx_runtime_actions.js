// Runs an exported ONNX model in ONNX Runtime (npm onnxruntime-node) on the rows of an
// observation CSV and writes the actions as CSV, for tests/apps/cli/export_test.cc.
// Usage: node onnx_runtime_actions.js MODEL.onnx OBSERVATIONS.csv ACTIONS.csv
const fs = require('fs');
const ort = require('onnxruntime-node');

async function main() {
  const [model, observations, out] = process.argv.slice(2);
  const lines = fs.readFileSync(observations, 'utf8').trim().split('\n');
  const width = lines[0].split(',').length;
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  const session = await ort.InferenceSession.create(model);
  const input = new ort.Tensor('float32', Float32Array.from(rows.flat()), [rows.length, width]);
  const result = await session.run({observation: input});
  const action = result.action;
  const [n, m] = action.dims;
  const text = [];
  for (let r = 0; r < n; ++r) text.push(Array.from(action.data.slice(r * m, (r + 1) * m)).join(','));
  fs.writeFileSync(out, text.join('\n') + '\n');
}

main().catch((e) => {
  console.error(e.message);
  process.exit(1);
});
