// End-to-end test of the served release bundle in Debian's headless Chromium.
//   node tests/e2e/e2e.mjs [dist]
// Serves `dist` on 127.0.0.1, loads the page, checks that there is no console error, that the
// canvas is drawn, that dragging the rotor-speed slider re-solves and changes the picture,
// reports the app's per-frame recompute time (performance.now, logged by the app), and checks
// that without WebGL the page says why instead of staying blank. Then: values set by hand (keyboard
// into the sliders' number fields) give the same text readout (#readout) as a link carrying them
// and as the link "Copy link" makes; a reload keeps them (browser storage); a hostile fragment
// opens the defaults; no request leaves the page's origin; and with the server stopped the page
// still loads (service worker).
// Screenshots go to target/e2e/.
import { spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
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

// Every request any page makes, to check that none leaves the origin.
const requests = [];
function watch(page, errors) {
  page.on('request', (request) => requests.push(request.url()));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(error.message));
}

async function loadedReadout(page, address) {
  // From a blank page: a change of fragment alone would not reload the app.
  await page.goto('about:blank');
  await page.goto(address);
  await page.waitForSelector('#status', { state: 'detached', timeout: 90_000 });
  await sleep(1500);
  return page.textContent('#readout');
}

// Keyboard focus on the n-th widget of the left panel (Tab order: Ω slider, Ω field, ω_f1
// slider, ω_f1 field, K slider, K field, g_h slider, g_h field, two unit boxes, load cases
// I–IV, two methods, preset, Reset, Component data, Copy link).
const TAB = { omega: 2, fuselage: 4, caseIII: 13, copyLink: 20 };
async function focus(page, n) {
  await page.mouse.click(150, 20); // the heading: takes focus from any widget
  await sleep(150);
  for (let i = 0; i < n; i++) {
    await page.keyboard.press('Tab');
    await sleep(60);
  }
}
async function typeInto(page, n, text) {
  await focus(page, n);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
  await sleep(400);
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
  await context.close();
  context = null;

  // By hand: Ω = 25, ω_f1 = 100, load case III.
  context = await launch();
  const laterErrors = [];
  const hand = context.pages()[0] ?? (await context.newPage());
  watch(hand, laterErrors);
  const initial = await loadedReadout(hand, url);
  await typeInto(hand, TAB.omega, '25');
  await typeInto(hand, TAB.fuselage, '100');
  await focus(hand, TAB.caseIII);
  await hand.keyboard.press('Space');
  await sleep(800);
  const byHand = await hand.textContent('#readout');
  await hand.screenshot({ path: join(out, 'by-hand.png') });
  check('values typed by hand re-solve', byHand.startsWith('Ω = 25 rad/s, ω_f1 = 100 rad/s') && byHand.includes('case III'), byHand.split('\n')[0]);
  check('the readout changed', byHand !== initial);
  await focus(hand, TAB.copyLink);
  await hand.keyboard.press('Space');
  await sleep(800);
  const copied = hand.url();
  check('"Copy link" puts the link in the address bar', copied.includes('#v=1&') && copied.includes('case=III'), copied);

  // A reload without the fragment returns the saved state.
  const reloaded = await loadedReadout(hand, url);
  check('a reload keeps the edited values', reloaded === byHand, reloaded.split('\n')[0]);

  // The same values as a link, in a browser with no saved state.
  const other = await launch();
  const linked = other.pages()[0] ?? (await other.newPage());
  watch(linked, laterErrors);
  const fragment = 'v=1&preset=tn3849&omega=25&wf=100&kf=6.2&kr=6.2&g=0.1&case=III&method=paper&mode=0&fu=rad-per-sec&su=rad-per-sec';
  const fromLink = await loadedReadout(linked, `${url}#${fragment}`);
  await linked.screenshot({ path: join(out, 'from-link.png') });
  check('a link shows the same readout as setting its values by hand', fromLink === byHand, fromLink.split('\n')[0]);
  const fromCopied = await loadedReadout(linked, copied);
  check('the copied link shows the same readout', fromCopied === byHand, fromCopied.split('\n')[0]);
  // Exports are browser downloads. The buttons by position (see target/e2e/from-link.png).
  const download = async (x, y) => {
    const [file] = await Promise.all([linked.waitForEvent('download', { timeout: 15_000 }), linked.mouse.click(x, y)]);
    return { name: file.suggestedFilename(), bytes: readFileSync(await file.path()) };
  };
  const csv = await download(717, 18);
  const header = csv.bytes.toString().split('\n')[0];
  check('the Campbell CSV downloads', csv.name === 'tandem-campbell.csv' && header.startsWith('omega') && csv.bytes.toString().split('\n').length > 400, `${csv.name}: ${header.slice(0, 60)}`);
  const png = await download(768, 18);
  const [width, height] = [png.bytes.readUInt32BE(16), png.bytes.readUInt32BE(20)];
  check('the Campbell PNG downloads', png.name === 'tandem-campbell.png' && png.bytes.toString('latin1', 1, 4) === 'PNG' && width > 440 && width < 520 && height > 320 && height < 420, `${png.name}: ${width}×${height}`);
  writeFileSync(join(out, 'campbell-export.png'), png.bytes);
  const response = await download(722, 403);
  check('the response CSV downloads', response.name === 'tandem-response-case-III.csv', response.name);

  const hostile = await loadedReadout(linked, `${url}#v=1&omega=NaN%00%%` + 'x'.repeat(70_000));
  await linked.screenshot({ path: join(out, 'hostile-link.png') });
  check('a hostile link opens the defaults', hostile === initial, hostile.split('\n')[0]);

  // A model file dropped on the page is imported: the preset with ω_f1 = 120 rad/s.
  const drop = (name, text) =>
    linked.evaluate(
      ([name, text]) => {
        const data = new DataTransfer();
        data.items.add(new File([text], name, { type: 'application/toml' }));
        const canvas = document.getElementById('tandem_canvas');
        for (const type of ['dragover', 'drop']) {
          canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
        }
      },
      [name, text],
    );
  const preset = readFileSync(new URL('../../assets/presets/tn3849.toml', import.meta.url), 'utf8');
  await drop('broken.toml', preset.replace('[engine]', '[engine]\nmass = "heavy"'));
  await sleep(1500);
  const refused = await linked.textContent('#readout');
  check('a broken dropped file changes nothing', refused === hostile, refused.split('\n')[0]);
  await drop('stiffer.toml', preset.replace('bending_frequency = 89.2', 'bending_frequency = 120.0'));
  await sleep(1500);
  const dropped = await linked.textContent('#readout');
  await linked.screenshot({ path: join(out, 'dropped.png') });
  check('a model file dropped on the page is imported', dropped.includes('ω_f1 = 120 rad/s') && dropped !== hostile, dropped.split('\n')[0]);
  await other.close();

  check('no console errors in these pages', laterErrors.length === 0, laterErrors.join(' | '));
  const foreign = requests.filter((r) => !r.startsWith(url) && !/^(data|blob|about):/.test(r));
  check('no request leaves the origin', foreign.length === 0 && requests.length > 0, foreign.join(' '));

  // Offline: the service worker answers once the server is gone.
  const ready = await hand.evaluate(async () => {
    const registration = await navigator.serviceWorker.ready;
    const cache = await caches.open('tandem-v1');
    return { active: Boolean(registration.active), cached: (await cache.keys()).length };
  });
  check('the service worker is active and has cached the page', ready.active && ready.cached >= 8, JSON.stringify(ready));
  server.kill();
  await sleep(500);
  const serverGone = await fetch(url).then(() => false, () => true);
  const offline = await loadedReadout(hand, url).catch((e) => String(e));
  await hand.screenshot({ path: join(out, 'offline.png') });
  check('with the server stopped the page still loads', serverGone && offline === byHand, offline.split('\n')[0]);
} catch (error) {
  check('e2e run', false, String(error));
} finally {
  if (context) await context.close();
  server.kill();
}
const failed = results.filter((ok) => !ok).length;
console.log(`e2e: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
