// End-to-end test of the served release bundle in Debian's headless Chromium.
//   node tests/e2e/e2e.mjs [dist]
// Serves `dist` on 127.0.0.1, loads the page, checks that there is no console error, that the
// canvas is drawn, that dragging the rotor-speed slider re-solves and changes the picture,
// reports the app's per-frame recompute time (performance.now, logged by the app), and checks
// that without WebGL the page says why instead of staying blank.
// Screenshots go to target/e2e/.
import { spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createRequire } from 'node:module';

// playwright-core is installed with the web tools (web/package.json).
const { chromium } = createRequire(new URL('../../web/package.json', import.meta.url))('playwright-core');

const dist = process.argv[2] ?? 'dist';
const port = 8091;
const url = `http://127.0.0.1:${port}/`;
const out = 'target/e2e';
mkdirSync(out, { recursive: true });

const results = [];
function check(name, ok, detail = '') {
  results.push(ok);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
}

const server = spawn('python3', ['-m', 'http.server', '--bind', '127.0.0.1', String(port), '--directory', dist], {
  stdio: 'ignore',
});
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function waitForServer() {
  for (let i = 0; i < 100; i++) {
    try {
      const response = await fetch(url);
      if (response.ok) return;
    } catch {}
    await sleep(100);
  }
  throw new Error(`server on ${url} did not start`);
}

// Distinct colours in a sample of the screenshot's pixels, and the share of sampled pixels
// that differ from another screenshot's.
async function pixelStats(page, png, other) {
  return page.evaluate(
    async ([a, b]) => {
      const decode = async (b64) => {
        const img = new Image();
        img.src = 'data:image/png;base64,' + b64;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const g = c.getContext('2d');
        g.drawImage(img, 0, 0);
        return g.getImageData(0, 0, c.width, c.height).data;
      };
      const da = await decode(a);
      const db = b ? await decode(b) : null;
      const colours = new Set();
      let differing = 0;
      let sampled = 0;
      for (let i = 0; i < da.length; i += 4 * 7) {
        colours.add((da[i] << 16) | (da[i + 1] << 8) | da[i + 2]);
        if (db) {
          sampled++;
          if (Math.abs(da[i] - db[i]) + Math.abs(da[i + 1] - db[i + 1]) + Math.abs(da[i + 2] - db[i + 2]) > 30) differing++;
        }
      }
      return { colours: colours.size, changed: db ? differing / sampled : 0 };
    },
    [png.toString('base64'), other ? other.toString('base64') : null],
  );
}

const flags = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-dev-shm-usage',
];

function launch(extra = []) {
  return chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'tandem-chromium-')), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: [...flags, ...extra],
  });
}

let context;
try {
  await waitForServer();
  context = await launch();
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  const recomputes = [];
  page.on('console', (message) => {
    const text = message.text();
    if (message.type() === 'error') errors.push(text);
    const match = /tandem recompute: omega=([\d.]+) ms=([\d.]+)/.exec(text);
    if (match) recomputes.push({ omega: Number(match[1]), ms: Number(match[2]) });
  });
  page.on('pageerror', (error) => errors.push(error.message));

  await page.goto(url);
  await page.waitForSelector('#status', { state: 'detached', timeout: 90_000 });
  await sleep(3000);
  const loaded = await page.screenshot({ path: join(out, 'loaded.png') });
  const first = await pixelStats(page, loaded);
  check('page loads without console errors', errors.length === 0, errors.join(' | '));
  check('the canvas is drawn', first.colours > 50, `${first.colours} distinct colours`);
  check('the app solved on start', recomputes.length > 0 && recomputes[0].omega === 30, JSON.stringify(recomputes[0]));

  // Drag the rotor-speed slider (the first slider of the left panel) to the left.
  const before = recomputes.length;
  // The slider rail spans x ≈ 8–138 (130 px, Ω 0–40) at y ≈ 78 (see target/e2e/loaded.png).
  const slider = { y: 78, from: 100, to: 30 };
  await page.mouse.move(slider.from, slider.y);
  await page.mouse.down();
  for (let x = slider.from; x >= slider.to; x -= 10) {
    await page.mouse.move(x, slider.y);
    await sleep(60);
  }
  await page.mouse.up();
  await sleep(1500);
  const dragged = await page.screenshot({ path: join(out, 'dragged.png') });
  const after = recomputes.slice(before);
  check('dragging the slider re-solves', after.length > 0 && after.at(-1).omega < 30, JSON.stringify(after.at(-1)));
  const change = await pixelStats(page, dragged, loaded);
  check('the picture changes', change.changed > 0.01, `${(100 * change.changed).toFixed(1)} % of sampled pixels`);
  check('still no console errors', errors.length === 0, errors.join(' | '));

  const times = recomputes.map((r) => r.ms).sort((a, b) => a - b);
  const median = times[Math.floor(times.length / 2)];
  const summary = { recomputes: times.length, median_ms: median, max_ms: times.at(-1) };
  writeFileSync(join(out, 'recompute.json'), JSON.stringify(summary, null, 2));
  console.log(`per-frame recompute in wasm: ${JSON.stringify(summary)}`);
  await context.close();
  context = null;

  // Without WebGL the page says so instead of staying blank.
  context = await launch(['--disable-webgl', '--disable-3d-apis']);
  const bare = context.pages()[0] ?? (await context.newPage());
  await bare.goto(url);
  const status = await bare.waitForSelector('#status.error', { timeout: 60_000 }).catch(() => null);
  const text = status ? await status.textContent() : '';
  await bare.screenshot({ path: join(out, 'no-webgl.png') });
  check('without WebGL the page shows a message', /could not start/.test(text ?? ''), text ?? '');
} catch (error) {
  check('e2e run', false, String(error));
} finally {
  if (context) await context.close();
  server.kill();
}
const failed = results.filter((ok) => !ok).length;
console.log(`e2e: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
