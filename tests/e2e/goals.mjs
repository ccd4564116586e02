// The page's speed figures beside their goals: reads target/e2e/timings.json (written by the
// e2e) and tests/e2e/goals.json, prints one row a goal, and exits 1 if a goal is not met.
//   node tests/e2e/goals.mjs [target/e2e/timings.json]
import { readFileSync } from 'node:fs';

const goals = JSON.parse(readFileSync(new URL('./goals.json', import.meta.url)));
const path = process.argv[2] ?? 'target/e2e/timings.json';
const timings = JSON.parse(readFileSync(path));
const rows = Object.entries(goals)
  .filter(([key]) => !key.startsWith('/'))
  .map(([key, { goal, what }]) => {
    const value = timings[key];
    const measured = typeof value === 'number' && value >= 0;
    return { key, what, value: measured ? value : '-', goal, met: measured && value <= goal };
  });
const width = Math.max(...rows.map((r) => r.what.length));
console.log(`${'figure'.padEnd(width)}  ${'ms'.padStart(8)}  ${'goal'.padStart(6)}  met`);
for (const r of rows) {
  const value = typeof r.value === 'number' ? r.value.toFixed(1) : r.value;
  console.log(`${r.what.padEnd(width)}  ${value.padStart(8)}  ${String(r.goal).padStart(6)}  ${r.met ? 'yes' : 'NO'}`);
}
const missed = rows.filter((r) => !r.met).length;
console.log(`goals: ${rows.length - missed} met, ${missed} not met (${path})`);
process.exit(missed === 0 ? 0 : 1);
