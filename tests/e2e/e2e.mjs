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
// Widgets are found by name in the layout the app publishes (#layout: rectangles in CSS pixels),
// never by pixel position. The crash screen is checked with the app's test trigger
// (#tandem-test-panic), and absurd models in links and dropped files are refused with a
// message (#notice) while the page keeps working.
// Screenshots go to target/e2e/. Every timing is recorded in target/e2e/timings.json and printed;
// none is a pass/fail goal here: the run fails on a timing only past 20 times its goal
// (tests/e2e/goals.json), a hang on any machine. scripts/bench-web.sh sets figures beside goals.
import { spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { deflateRawSync, inflateRawSync } from 'node:zlib';
import { createRequire } from 'node:module';

// playwright-core is installed with the web tools (web/package.json).
const { chromium } = createRequire(new URL('../../web/package.json', import.meta.url))('playwright-core');

const dist = process.argv[2] ?? 'dist';
const port = Number(process.env.TANDEM_E2E_PORT ?? 8091); // another port beside a running e2e
const url = `http://127.0.0.1:${port}/`;
const out = 'target/e2e';
mkdirSync(out, { recursive: true });

const results = [];
// The speed goals, and the figures measured against them (keys as in goals.json).
const goals = JSON.parse(readFileSync(new URL('./goals.json', import.meta.url)));
const HANG = 20;
const timings = {};
function record(prefix, figures) {
  for (const [key, value] of Object.entries(figures)) timings[prefix ? `${prefix}.${key}` : key] = value;
}
function check(name, ok, detail = '') {
  results.push(ok);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
}
// Where the run's time goes: each part's wall-clock seconds, printed as it ends and recorded
// under `e2e_seconds` in timings.json (none is a goal).
const sections = {};
let section = null;
function part(name) {
  const now = Date.now();
  if (section) {
    sections[section.name] = Math.round((now - section.started) / 100) / 10;
    console.log(`  (${section.name}: ${sections[section.name]} s)`);
  }
  section = name ? { name, started: now } : null;
}
const runStarted = Date.now();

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

// The page at `address`, loaded, once its readout is there and its layout has settled (the
// same for two frames running), instead of a fixed wait.
async function loadedReadout(page, address) {
  // From a blank page: a change of fragment alone would not reload the app.
  await page.goto('about:blank');
  await page.goto(address);
  await page.waitForSelector('#status', { state: 'detached', timeout: 90_000 });
  await page.waitForFunction(() => document.getElementById('readout')?.textContent, null, { timeout: 20_000 });
  await publishedLayout(page, []);
  await sleep(300);
  return page.textContent('#readout');
}

// The rectangle [left, top, width, height] of a panel or widget the app recorded by `name`.
async function rect(page, name) {
  const layout = JSON.parse((await page.textContent('#layout')) || '{}');
  if (!layout[name]) throw new Error(`${name} is not in the published layout: ${Object.keys(layout).join(', ')}`);
  return layout[name];
}
async function centre(page, name) {
  const [x, y, w, h] = await rect(page, name);
  return { x: x + w / 2, y: y + h / 2 };
}
async function click(page, name, wait = 400) {
  const { x, y } = await centre(page, name);
  await page.mouse.click(x, y);
  if (wait) await sleep(wait);
}
// The published layout once the app has drawn what was asked: every name of `names` in it,
// unlike `before` (its JSON) if given, and the same for two frames running.
let layoutWaits = 0;
async function publishedLayout(page, names, before = null) {
  layoutWaits += 1;
  await page.waitForFunction(
    ([names, before, call]) => {
      const text = document.getElementById('layout')?.textContent || '{}';
      const seen = window.tandemLayoutWait ?? {};
      if (seen.call !== call) Object.assign(seen, { call, last: null, same: 0 });
      window.tandemLayoutWait = seen;
      const layout = JSON.parse(text);
      const ready = names.every((n) => n in layout) && (before === null || JSON.stringify(layout) !== before);
      seen.same = ready && text === seen.last ? seen.same + 1 : 0;
      seen.last = text;
      return seen.same >= 2;
    },
    [names, before, layoutWaits],
    { polling: 'raf', timeout: 20_000 },
  ).catch(async (error) => {
    const shown = Object.keys(JSON.parse((await page.textContent('#layout')) || '{}'));
    throw new Error(`no layout with ${names.join(', ')}${before ? ', changed' : ''}: ${shown.join(', ')} (${error.message})`);
  });
  return JSON.parse((await page.textContent('#layout')) || '{}');
}
// Types into a slider's number field: a click opens it for editing.
async function typeInto(page, slider, text) {
  await click(page, `${slider}.field`);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
  await sleep(400);
}
// #notice holds every message shown, one a line, oldest first: the newest is the last.
const notice = async (page) => ((await page.textContent('#notice')) ?? '').split('\n').at(-1);

// Link models: JSON, raw deflate, base64url, as the app writes them.
const decodeModel = (text) => JSON.parse(inflateRawSync(Buffer.from(text, 'base64url')).toString());
const encodeModel = (model) => deflateRawSync(Buffer.from(JSON.stringify(model))).toString('base64url');

let context;
try {
  part('start-up, sizes, projector, drag');
  await waitForServer();
  context = await launch();
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  const recomputes = [];
  const startTimes = {};
  page.on('console', (message) => {
    const text = message.text();
    if (message.type() === 'error') errors.push(text);
    const started = /tandem start: (\w+) at (\d+) ms/.exec(text);
    if (started) startTimes[`${started[1]}_ms`] = Number(started[2]);
    const match = /tandem recompute: omega=([\d.]+) ms=([\d.]+)/.exec(text);
    if (match) recomputes.push({ omega: Number(match[1]), ms: Number(match[2]) });
  });
  page.on('pageerror', (error) => errors.push(error.message));

  // When the first readout appears, against the page's start (reported, not asserted: timing
  // targets live in docs/PERFORMANCE.md).
  await page.addInitScript(() => {
    new MutationObserver(() => {
      const readout = document.getElementById('readout');
      if (readout?.textContent && !window.tandemFirstReadout) window.tandemFirstReadout = performance.now();
    }).observe(document, { subtree: true, childList: true, characterData: true });
  });
  await page.goto(url);
  await page.waitForSelector('#status', { state: 'detached', timeout: 90_000 });
  await sleep(3000);
  const startup = await page.evaluate(() => {
    const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'));
    const js = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.js') && !e.name.endsWith('sw.js'));
    const nav = performance.getEntriesByType('navigation')[0];
    return {
      first_readout_ms: Math.round(window.tandemFirstReadout ?? -1),
      dom_content_loaded_ms: Math.round(nav?.domContentLoadedEventEnd ?? -1),
      wasm_fetched_ms: Math.round(wasm?.responseEnd ?? -1),
      js_fetched_ms: Math.round(js?.responseEnd ?? -1),
    };
  });
  // main: the module compiled and started; app: eframe is up and creates the app.
  Object.assign(startup, startTimes, { first_analysis_ms: recomputes[0]?.ms });
  console.log(`start-up: ${JSON.stringify(startup)}`);
  record('', startup);
  const loaded = await page.screenshot({ path: join(out, 'loaded.png') });
  const first = await pixelStats(page, loaded);
  check('page loads without console errors', errors.length === 0, errors.join(' | '));
  check('the canvas is drawn', first.colours > 50, `${first.colours} distinct colours`);
  check('the app solved on start', recomputes.length > 0 && recomputes[0].omega === 30, JSON.stringify(recomputes[0]));

  // At every screen size the panels shown lie inside the window and do not overlap: all five
  // side by side from 900 px up, one at a time under tabs below (a phone, a tablet upright).
  const sizes = [[1024, 768], [1280, 800], [1366, 768], [1920, 1080], [2560, 1440], [390, 844], [820, 1180]];
  const panelNames = ['tabs', 'controls', 'campbell', 'mode_shape', 'response', 'lower'];
  const overlap = (a, b) => a[0] < b[0] + b[2] - 0.5 && b[0] < a[0] + a[2] - 0.5 && a[1] < b[1] + b[3] - 0.5 && b[1] < a[1] + a[3] - 0.5;
  // Each size and view is checked once the layout has changed and settled, not after a
  // fixed time.
  const settledAfter = async (act) => {
    const before = JSON.stringify(JSON.parse((await page.textContent('#layout')) || '{}'));
    await act();
    return publishedLayout(page, [], before);
  };
  for (const [width, height] of sizes) {
    const layout = await settledAfter(() => page.setViewportSize({ width, height }));
    const shown = panelNames.filter((n) => layout[n]).map((n) => [n, layout[n]]);
    const expected = width >= 900 ? 5 : 2; // the controls and four panels, or the tabs and one
    const inside = shown.every(([, r]) => r[0] >= -0.5 && r[1] >= -0.5 && r[0] + r[2] <= width + 0.5 && r[1] + r[3] <= height + 0.5);
    const disjoint = shown.every(([a, ra], i) => shown.every(([b, rb], j) => i === j || !overlap(ra, rb)));
    // Each plot shown lies within its panel: a header that does not wrap pushes it out.
    const within = (r, c) => r[0] >= c[0] - 0.5 && r[1] >= c[1] - 0.5 && r[0] + r[2] <= c[0] + c[2] + 0.5 && r[1] + r[3] <= c[1] + c[3] + 0.5;
    const plots = ['campbell', 'mode_shape', 'response', 'lower'].filter((n) => layout[n] && layout[`${n}.plot`]);
    const plotsWithin = plots.every((n) => within(layout[`${n}.plot`], layout[n]));
    await page.screenshot({ path: join(out, `size-${width}x${height}.png`) });
    check(`at ${width}×${height} the panels fit the window without overlapping, each plot in its panel`, shown.length === expected && inside && disjoint && plotsWithin, JSON.stringify(shown.concat(plots.map((n) => [`${n}.plot`, layout[`${n}.plot`]]))));
  }
  // The projector view (key P) at 1024×768: two plots and the sliders, nothing overlapping.
  await settledAfter(() => page.setViewportSize({ width: 1024, height: 768 }));
  await page.focus('#tandem_canvas'); // the keys go to the app, no widget has focus
  {
    const layout = await settledAfter(() => page.keyboard.press('p'));
    const shown = ['tabs', 'controls', 'campbell', 'mode_shape'].filter((n) => layout[n]).map((n) => [n, layout[n]]);
    const inside = shown.every(([, r]) => r[0] >= -0.5 && r[1] >= -0.5 && r[0] + r[2] <= 1024.5 && r[1] + r[3] <= 768.5);
    const disjoint = shown.every(([a, ra], i) => shown.every(([b, rb], j) => i === j || !overlap(ra, rb)));
    await page.screenshot({ path: join(out, 'projector-1024x768.png') });
    check('the projector view shows two plots and the sliders at 1024×768', shown.length === 4 && inside && disjoint && !layout.response, JSON.stringify(shown));
    await settledAfter(() => page.keyboard.press('p'));
  }
  await settledAfter(() => page.setViewportSize({ width: 1280, height: 800 }));
  await sleep(500);

  // Drag the rotor-speed slider's handle to the left along its rail.
  const before = recomputes.length;
  const [railX, railY, railW, railH] = await rect(page, 'Rotor speed Ω.rail');
  const y = railY + railH / 2;
  const from = railX + railW * 0.75; // Ω = 30 of 0–40
  const to = railX + railW * 0.25;
  await page.mouse.move(from, y);
  await page.mouse.down();
  for (let x = from; x >= to; x -= 10) {
    await page.mouse.move(x, y);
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
  const summary = { recomputes: times.length, median_ms: median, max_ms: times.at(-1), ...startup };
  console.log(`per-frame recompute in wasm: ${JSON.stringify(summary)}`);
  record('paper_drag', { recomputes: times.length, median_ms: median, max_ms: times.at(-1) });
  await context.close();
  context = null;

  part('no WebGL');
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

  part('by hand, links, downloads, hostile input');
  // By hand: Ω = 25, ω_f1 = 100, load case III.
  context = await launch();
  const laterErrors = [];
  const hand = context.pages()[0] ?? (await context.newPage());
  watch(hand, laterErrors);
  const initial = await loadedReadout(hand, url);
  await typeInto(hand, 'Rotor speed Ω', '25');
  await typeInto(hand, 'Fuselage ω_f1', '100');
  await click(hand, 'case III');
  await sleep(400);
  const byHand = await hand.textContent('#readout');
  await hand.screenshot({ path: join(out, 'by-hand.png') });
  check('values typed by hand re-solve', byHand.startsWith('Ω = 25 rad/s, ω_f1 = 100 rad/s') && byHand.includes('case III'), byHand.split('\n')[0]);
  check('the readout changed', byHand !== initial);
  await click(hand, 'copy_link');
  await sleep(400);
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
  // Exports are browser downloads.
  const download = async (button) => {
    const { x, y } = await centre(linked, button);
    const [file] = await Promise.all([linked.waitForEvent('download', { timeout: 15_000 }), linked.mouse.click(x, y)]);
    return { name: file.suggestedFilename(), bytes: readFileSync(await file.path()) };
  };
  const csv = await download('campbell.csv');
  const header = csv.bytes.toString().split('\n')[0];
  check('the Campbell CSV downloads', csv.name === 'tandem-campbell.csv' && header.startsWith('omega') && csv.bytes.toString().split('\n').length > 400, `${csv.name}: ${header.slice(0, 60)}`);
  const png = await download('campbell.png');
  const [width, height] = [png.bytes.readUInt32BE(16), png.bytes.readUInt32BE(20)];
  // The picture is the plot with its axes: most of the Campbell panel, never more.
  const [, , panelW, panelH] = await rect(linked, 'campbell');
  const fits = width <= panelW + 1 && width > 0.8 * panelW && height <= panelH + 1 && height > 0.6 * panelH;
  check('the Campbell PNG downloads', png.name === 'tandem-campbell.png' && png.bytes.toString('latin1', 1, 4) === 'PNG' && fits, `${png.name}: ${width}×${height} of a ${panelW}×${panelH} panel`);
  writeFileSync(join(out, 'campbell-export.png'), png.bytes);
  const response = await download('response.csv');
  check('the response CSV downloads', response.name === 'tandem-response-case-III.csv', response.name);

  const hostile = await loadedReadout(linked, `${url}#v=1&omega=NaN%00%%` + 'x'.repeat(70_000));
  await linked.screenshot({ path: join(out, 'hostile-link.png') });
  check('a hostile link opens the defaults', hostile === initial, hostile.split('\n')[0]);

  // A model file dropped on the page is imported: the preset with ω_f1 = 120 rad/s. Each drop
  // is read once the app has said what it made of the file (a new line in #notice) and its
  // layout has settled, not after a fixed time (at most 20 s: the checks then say what is
  // shown).
  const drop = async (name, text) => {
    const before = (await linked.textContent('#notice')) ?? '';
    await linked.evaluate(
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
    await linked.waitForFunction((before) => (document.getElementById('notice')?.textContent ?? '') !== before, before, { timeout: 20_000 }).catch(() => {});
    await publishedLayout(linked, []);
    await sleep(300);
  };
  const preset = readFileSync(new URL('../../assets/presets/tn3849.toml', import.meta.url), 'utf8');
  await drop('broken.toml', preset.replace('[engine]', '[engine]\nmass = "heavy"'));
  const refused = await linked.textContent('#readout');
  check('a broken dropped file changes nothing', refused === hostile, refused.split('\n')[0]);
  await drop('stiffer.toml', preset.replace('bending_frequency = 89.2', 'bending_frequency = 120.0'));
  const dropped = await linked.textContent('#readout');
  await linked.screenshot({ path: join(out, 'dropped.png') });
  check('a model file dropped on the page is imported', dropped.includes('ω_f1 = 120 rad/s') && dropped !== hostile, dropped.split('\n')[0]);

  // Absurd but well-formed models: refused with a message naming the field, the page works on.
  await click(linked, 'copy_link');
  const edited = new URL(linked.url()).hash.slice(1);
  const model = decodeModel(new URLSearchParams(edited).get('model'));
  for (const [what, blades] of [['a million blades', 1_000_000], ['2^31 blades', 2 ** 31]]) {
    const absurd = structuredClone(model);
    absurd.rotor.front.blades = blades;
    const params = new URLSearchParams(edited);
    params.set('model', encodeModel(absurd));
    const opened = await loadedReadout(linked, `${url}#${params}`);
    const said = await notice(linked);
    check(`a link with ${what} opens the defaults and says why`, opened === initial && said.includes('rotor.front.blades'), said);
  }
  await drop('blades.toml', preset.replace('blades = 3', 'blades = 1000000'));
  const saidDrop = await notice(linked);
  check('a dropped file with a million blades is refused by name', saidDrop.includes('rotor.front.blades') && (await linked.textContent('#readout')) === initial, saidDrop);
  // 1000 stations in every table and 64 blades: at the bounds, so it is solved.
  const bladeTable = Array.from({ length: 1000 }, (_, i) => {
    const u = (i + 0.5) / 1000;
    return `  { r = ${210 * u}, mass = 0.0009, mode = ${6 * u * u - 6 * u + 1} },`;
  }).join('\n');
  const fuselageTable = Array.from({ length: 1000 }, (_, i) => {
    const s = i / 999;
    return `  { s_over_l = ${s}, length = 0.5, mass = 0.01, mode = ${Math.cos(2 * Math.PI * s)} },`;
  }).join('\n');
  const big = preset
    .replaceAll('blades = 3 ', 'blades = 64 ')
    .replace(/stations = \[[^\]]*\]/g, (_, offset) => `stations = [\n${offset < preset.indexOf('[fuselage]') ? bladeTable : fuselageTable}\n]`);
  await drop('big.toml', big);
  const saidBig = await notice(linked);
  const bigReadout = await linked.textContent('#readout');
  await linked.screenshot({ path: join(out, 'thousand-stations.png') });
  check('1000 stations in every table and 64 blades are solved', saidBig.startsWith('Imported big.toml.') && bigReadout !== dropped, `${saidBig} / ${bigReadout.split('\n')[1]}`);
  await other.close();

  part('lessons');
  // Every step of every shipped lesson opens and sets its values: walked below with N and B
  // (the rotor speed each step sets is checked on the frame that shows it), from links that
  // open a lesson at its first step and, here, one that opens the tn3849 lesson at its last.
  {
    const lessonText = readFileSync(new URL('../../assets/lessons/tn3849.toml', import.meta.url), 'utf8');
    const omegas = [...lessonText.matchAll(/^set = \{ omega = ([\d.]+)/gm)].map((m) => Number(m[1]));
    const lessonContext = await launch();
    const lessonPage = lessonContext.pages()[0] ?? (await lessonContext.newPage());
    const lessonErrors = [];
    watch(lessonPage, lessonErrors);
    const last = await loadedReadout(lessonPage, `${url}#lesson=tn3849&step=${omegas.length}`);
    const lastLayout = JSON.parse((await lessonPage.textContent('#layout')) || '{}');
    check(`a link opens the lesson at its last step and sets its values (step ${omegas.length})`, omegas.length >= 8 && last.startsWith(`Ω = ${omegas.at(-1)} rad/s`) && Boolean(lastLayout[`lesson.step${omegas.length}`]) && lessonErrors.length === 0, `${last.split('\n')[0]} | ${lessonErrors.join(' | ')}`);
    // Every step of every shipped lesson where a browser can go wrong and the native kittest
    // cannot (tests/app.rs walks every step at six sizes, 1024 × 768 to 2560 × 1440, both
    // views, shown and hidden, with the same checks): the canvas resized by the page, the keys
    // and clicks through the browser. At the projector's 1024 × 768 in both views, the band
    // hidden in the projector view (how a lecture shows the plots); on a phone upright, the
    // band shown and hidden (it takes much of the height). The band covers no panel the step
    // points at, each lies in the window, and each one's plot (`<panel>.plot`) is there to read —
    // inside its panel and the window, not under the band, at least 200 × 120 px, and in the
    // projector view under a chrome of at most a third of the panel. The steps are walked with
    // N and B, each checked on the frame that shows it (its title is published as
    // `lesson.step<N>`), never after a fixed time; on the first pass, that it set its rotor
    // speed. The larger sizes cost the most here (each frame drawn in software, about 0.4 s
    // at 2560 × 1440) and are the kittest's (docs/PERFORMANCE.md, 2026-12-22).
    part('lesson plots');
    const bandStarted = Date.now();
    const covered = [];
    // [width, height, views: [projector, [hidden…]]…]
    const bandSizes = [[1024, 768, [[false, [false]], [true, [false, true]]]], [390, 844, [[false, [false, true]]]]];
    const lessonsDir = new URL('../../assets/lessons/', import.meta.url);
    const shipped = readdirSync(lessonsDir).filter((f) => f.endsWith('.toml')).sort().map((file) => {
      const text = readFileSync(new URL(file, lessonsDir), 'utf8');
      const omegas = [...text.matchAll(/^set = \{ omega = ([\d.]+)/gm)].map((m) => Number(m[1]));
      return { name: /^name = "([^"]+)"/m.exec(text)[1], steps: text.match(/^\[\[step\]\]$/gm).length, omegas };
    });
    let checked = 0;
    const checkStep = (layout, where, width, height, projector) => {
      checked += 1;
      const band = layout.lesson;
      if (!band) covered.push(`${where}: no band`);
      const inWindow = (r) => r[0] >= -0.5 && r[1] >= -0.5 && r[0] + r[2] <= width + 0.5 && r[1] + r[3] <= height + 0.5;
      const within = (r, c) => r[0] >= c[0] - 0.5 && r[1] >= c[1] - 0.5 && r[0] + r[2] <= c[0] + c[2] + 0.5 && r[1] + r[3] <= c[1] + c[3] + 0.5;
      for (const [name, r] of Object.entries(layout).filter(([n]) => n.startsWith('highlight.'))) {
        if (!inWindow(r) || (band && overlap(r, band))) covered.push(`${where}: ${name} ${JSON.stringify(r)} band ${JSON.stringify(band)}`);
        const panel = name.slice('highlight.'.length);
        if (panel === 'controls') continue;
        const plot = layout[`${panel}.plot`];
        const around = layout[panel];
        const readable = plot && around && within(plot, around) && inWindow(plot) && !(band && overlap(plot, band))
          && plot[2] >= 199.5 && plot[3] >= 119.5 && (!projector || plot[1] - around[1] <= around[3] / 3 + 0.5);
        if (!readable) covered.push(`${where}: ${panel}.plot ${JSON.stringify(plot)} in ${JSON.stringify(around)} band ${JSON.stringify(band)}`);
      }
    };
    const unset = [];
    const bySize = {};
    const walk = async (page, lessons) => {
      for (const { name, steps, omegas } of lessons) {
        if (omegas.length !== steps) unset.push(`${name}: ${omegas.length} of ${steps} steps set the rotor speed`);
        await loadedReadout(page, `${url}#lesson=${name}&step=1`);
        await page.focus('#tandem_canvas');
        // Each pass walks from the step shown to the other end, checking every step.
        let step = 1;
        const changed = async (act, names) => {
          const before = JSON.stringify(JSON.parse((await page.textContent('#layout')) || '{}'));
          await act();
          return publishedLayout(page, [`lesson.step${step}`, ...names], before);
        };
        for (const [sizeIndex, [width, height, views]] of bandSizes.entries()) {
          const size = `${width}×${height}`;
          const sizeStarted = Date.now();
          let layout = await changed(() => page.setViewportSize({ width, height }), []);
          for (const [projector, hiddens] of views) {
            if (projector) layout = await changed(() => page.keyboard.press('p'), []);
            for (const hidden of hiddens) {
              if (hidden) layout = await changed(() => click(page, 'lesson.hide', 0), ['lesson.show']);
              const [key, by, last] = step === 1 ? ['n', 1, steps] : ['b', -1, 1];
              for (;;) {
                const where = `${name} ${size}${projector ? ' projector' : ''}${hidden ? ' hidden' : ''} step ${step}`;
                checkStep(layout, where, width, height, projector);
                if (sizeIndex === 0 && !projector && !hidden) {
                  const shown = (await page.textContent('#readout')) || '';
                  if (!shown.startsWith(`Ω = ${omegas[step - 1]} rad/s`)) unset.push(`${where}: ${shown.split('\n')[0]}`);
                  if (name === 'tn3849' && step === 1) await page.screenshot({ path: join(out, 'lesson-step-1.png') });
                }
                if (projector && width === 1024 && step === 3 && !hidden) await page.screenshot({ path: join(out, `lesson-${name}-projector-1024x768.png`) });
                if (!projector && width === 1024 && step === 3) await page.screenshot({ path: join(out, `lesson-${name}-1024x768.png`) });
                if (step === last) break;
                step += by;
                layout = await changed(() => page.keyboard.press(key), []);
              }
              if (hidden) layout = await changed(() => click(page, 'lesson.show', 0), ['lesson.hide']);
            }
            if (projector) layout = await changed(() => page.keyboard.press('p'), []);
          }
          bySize[size] = (bySize[size] ?? 0) + (Date.now() - sizeStarted) / 1000;
        }
      }
    };
    await walk(lessonPage, shipped);
    const bandSeconds = (Date.now() - bandStarted) / 1000;
    record('lesson_plots', { seconds: bandSeconds, checks: checked });
    console.log(`lesson plots, seconds by size: ${JSON.stringify(bySize)}`);
    check(`every step of every lesson sets its rotor speed, walked with N (${shipped.reduce((n, l) => n + l.steps, 0)} steps)`, unset.length === 0 && lessonErrors.length === 0, [...unset, ...lessonErrors].slice(0, 4).join(' | '));
    check(`the lesson's band covers no highlighted panel and each one's plot is readable (${shipped.map((l) => `${l.name} ${l.steps}`).join(', ')} steps; 1024×768 both views, the projector's hidden too, 390×844 shown and hidden; ${checked} checks in ${bandSeconds.toFixed(0)} s)`, covered.length === 0 && shipped.length >= 4, covered.slice(0, 4).join(' | '));
    part('lesson in a link');
    // A lecturer's own lesson in a link (its file deflated, base64url): it opens at its step.
    {
      const own = lessonText.replace('name = "tn3849"', 'name = "my-lesson"');
      const data = deflateRawSync(Buffer.from(own, 'utf8'), { level: 9 }).toString('base64url');
      await lessonPage.setViewportSize({ width: 1280, height: 800 });
      const shown = await loadedReadout(lessonPage, `${url}#lesson-file=${data}&step=2`);
      await sleep(800);
      const layout = JSON.parse((await lessonPage.textContent('#layout')) || '{}');
      check(`a lesson carried by its link (${data.length} characters) opens at its step`, shown.startsWith(`Ω = ${omegas[1]} rad/s`) && layout.lesson && lessonErrors.length === 0, `${shown.split('\n')[0]} | ${lessonErrors.join(' | ')}`);
    }
    await lessonContext.close();
  }

  part('lesson writer');
  // The lesson writer: opened from the controls (scrolled to), docked beside the plots, never
  // over them; a step recorded and the Campbell diagram picked by clicking it, with no error.
  {
    const writerContext = await launch();
    const writerPage = writerContext.pages()[0] ?? (await writerContext.newPage());
    const writerErrors = [];
    watch(writerPage, writerErrors);
    const overlaps = [];
    for (const [width, height] of [[1366, 768], [1024, 768]]) {
      await writerPage.setViewportSize({ width, height });
      await loadedReadout(writerPage, url);
      const controls = await centre(writerPage, 'controls');
      await writerPage.mouse.move(controls.x, controls.y);
      await writerPage.mouse.wheel(0, 3000);
      await sleep(600);
      // The saved state keeps the writer open from the last size.
      const before = JSON.parse((await writerPage.textContent('#layout')) || '{}');
      if (!before.writer) await click(writerPage, 'write_lesson');
      await sleep(600);
      await click(writerPage, 'writer.record');
      await click(writerPage, 'writer.pick');
      await click(writerPage, 'campbell');
      await sleep(400);
      const layout = JSON.parse((await writerPage.textContent('#layout')) || '{}');
      const writer = layout.writer;
      if (!writer) overlaps.push(`${width}x${height}: no writer`);
      for (const name of ['campbell', 'mode_shape', 'response', 'lower']) {
        const r = layout[name];
        if (!writer || !r) continue;
        const apart = r[0] + r[2] <= writer[0] + 1 || writer[0] + writer[2] <= r[0] + 1
          || r[1] + r[3] <= writer[1] + 1 || writer[1] + writer[3] <= r[1] + 1;
        if (!apart || r[2] < 200) overlaps.push(`${width}x${height}: ${name} ${r} under or squeezed by the writer ${writer}`);
      }
      await writerPage.screenshot({ path: join(out, `writer-${width}x${height}.png`) });
    }
    check('the lesson writer docks beside the plots at 1366×768 and 1024×768, none covered, a step recorded and a panel picked', overlaps.length === 0 && writerErrors.length === 0, [...overlaps, ...writerErrors].join(' | '));
    await writerContext.close();
  }

  part('structure, N = 3');
  // The structural tab: the example with structural tables opens in one click, and its
  // component modes, the convergence in N and the Campbell overlay are drawn, with no error.
  {
    const structureContext = await launch();
    const structurePage = structureContext.pages()[0] ?? (await structureContext.newPage());
    const structureErrors = [];
    watch(structurePage, structureErrors);
    await loadedReadout(structurePage, url);
    await click(structurePage, 'lower.Structure');
    await click(structurePage, 'structure.open_example');
    await sleep(2000);
    const said = await notice(structurePage);
    const layout = JSON.parse((await structurePage.textContent('#layout')) || '{}');
    await structurePage.screenshot({ path: join(out, 'structure.png') });
    check('the structure tab opens the example and draws its modes and convergence', said.startsWith('Imported tn3849-structure.toml') && layout['structure.convergence'] && layout['structure.component_modes'] && structureErrors.length === 0, `${said} | ${structureErrors.join(' | ')}`);
    // N = 3 modes per component on the overlay, then Ω dragged: the per-frame recompute of a
    // structural model (the turning blades and the convergence's syntheses), reported.
    const structureRecomputes = [];
    structurePage.on('console', (message) => {
      const match = /tandem recompute: omega=([\d.]+) ms=([\d.]+)/.exec(message.text());
      if (match) structureRecomputes.push({ omega: Number(match[1]), ms: Number(match[2]) });
    });
    for (const name of ['structure.fuselage_modes', 'structure.front_modes', 'structure.rear_modes']) {
      await typeInto(structurePage, name, '3');
      await sleep(800);
    }
    await structurePage.screenshot({ path: join(out, 'structure-n3.png') });
    const atN = structureRecomputes.length;
    const [sX, sY, sW, sH] = await rect(structurePage, 'Rotor speed Ω.rail');
    await structurePage.mouse.move(sX + sW * 0.75, sY + sH / 2);
    await structurePage.mouse.down();
    for (let x = sX + sW * 0.75; x >= sX + sW * 0.5; x -= 2) {
      await structurePage.mouse.move(x, sY + sH / 2);
      await sleep(60);
    }
    await structurePage.mouse.up();
    await sleep(1000);
    const dragTimes = structureRecomputes.slice(atN).map((r) => r.ms).sort((a, b) => a - b);
    const structureSummary = { overlay_ms: structureRecomputes[atN - 1]?.ms, recomputes: dragTimes.length, median_ms: dragTimes[Math.floor(dragTimes.length / 2)], max_ms: dragTimes.at(-1) };
    console.log(`per-frame recompute in wasm, structural model, N = 3 overlay: ${JSON.stringify(structureSummary)}`);
    record('structure_drag', structureSummary);
    check('dragging Ω with a structural model re-solves without error', dragTimes.length > 0 && structureErrors.length === 0, structureErrors.join(' | '));
    // The N = 3 coupled modes: open their table, draw one with its uncoupled component.
    const opened = JSON.parse((await structurePage.textContent('#layout')) || '{}');
    if (!opened['structure.coupled_mode_9']) await click(structurePage, 'structure.coupled');
    await click(structurePage, 'structure.coupled_mode_9');
    await click(structurePage, 'mode_shape.uncoupled');
    await sleep(600);
    await structurePage.screenshot({ path: join(out, 'structure-coupled-mode.png') });
    const drawn = JSON.parse((await structurePage.textContent('#layout')) || '{}');
    check('a coupled mode of the N = 3 model is drawn from the Structure tab', Boolean(drawn['structure.coupled_mode_9']) && structureErrors.length === 0, structureErrors.join(' | '));
    // The N = 3 model in every plot, then Ω and g_h dragged: each frame's recompute recorded
    // (median, 90th percentile, slowest; the tail moves with the machine's load).
    await click(structurePage, 'controls.basis_structure');
    await sleep(2500);
    const readout = (await structurePage.textContent('#readout')) || '';
    await structurePage.screenshot({ path: join(out, 'n-mode-model.png') });
    const atModel = structureRecomputes.length;
    for (const slider of ['Rotor speed Ω.rail', 'Damping g_h.rail']) {
      const [x0, y0, w0, h0] = await rect(structurePage, slider);
      await structurePage.mouse.move(x0 + w0 * 0.7, y0 + h0 / 2);
      await structurePage.mouse.down();
      for (let x = x0 + w0 * 0.7; x >= x0 + w0 * 0.45; x -= 2) {
        await structurePage.mouse.move(x, y0 + h0 / 2);
        await sleep(60);
      }
      await structurePage.mouse.up();
      await sleep(800);
    }
    const modelTimes = structureRecomputes.slice(atModel).map((r) => r.ms).sort((a, b) => a - b);
    const at = (q) => modelTimes[Math.min(modelTimes.length - 1, Math.floor(q * modelTimes.length))];
    const modelSummary = { recomputes: modelTimes.length, median_ms: at(0.5), p90_ms: at(0.9), max_ms: modelTimes.at(-1) };
    console.log(`per-frame recompute in wasm, the N = 3 model in every plot: ${JSON.stringify(modelSummary)}`);
    record('n_mode_drag', modelSummary);
    check('the N = 3 model shows in every plot and re-solves as the sliders are dragged', readout.includes('N-mode model (3 per component)') && modelTimes.length > 10 && structureErrors.length === 0, `${readout.split('\n')[0]} | ${JSON.stringify(modelSummary)} | ${structureErrors.join(' | ')}`);
    await structureContext.close();
  }

  part('absorber');
  // An absorber at the cockpit tuned to 3P, from a link: every plot with it (one mode more), the
  // helicopter without it faint; Ω dragged, each frame's recompute recorded.
  {
    const absorberContext = await launch();
    const absorberPage = absorberContext.pages()[0] ?? (await absorberContext.newPage());
    const absorberErrors = [];
    watch(absorberPage, absorberErrors);
    const absorberTimes = [];
    absorberPage.on('console', (message) => {
      const match = /tandem recompute: omega=([\d.]+) ms=([\d.]+)/.exec(message.text());
      if (match) absorberTimes.push(Number(match[2]));
    });
    await absorberPage.setViewportSize({ width: 1366, height: 768 });
    const withAbsorber = await loadedReadout(absorberPage, `${url}#v=1&preset=tn3849&omega=30&wf=89.2&kf=6.2&kr=6.2&g=0.1&case=III&method=full&mode=4&fu=rad-per-sec&su=rad-per-sec&ab=0:0.28:90:0`);
    await absorberPage.screenshot({ path: join(out, 'absorber.png') });
    const lines = withAbsorber.split('\n');
    const atLoad = absorberTimes.length;
    const [aX, aY, aW, aH] = await rect(absorberPage, 'Rotor speed Ω.rail');
    await absorberPage.mouse.move(aX + aW * 0.75, aY + aH / 2);
    await absorberPage.mouse.down();
    for (let x = aX + aW * 0.75; x >= aX + aW * 0.6; x -= 2) {
      await absorberPage.mouse.move(x, aY + aH / 2);
      await sleep(60);
    }
    await absorberPage.mouse.up();
    await sleep(800);
    const times = absorberTimes.slice(atLoad).sort((a, b) => a - b);
    const absorberSummary = { recomputes: times.length, median_ms: times[Math.floor(times.length / 2)], max_ms: times.at(-1) };
    console.log(`per-frame recompute in wasm, one absorber: ${JSON.stringify(absorberSummary)}`);
    record('absorber_drag', absorberSummary);
    check('a link with an absorber shows the helicopter with it (seven modes) and re-solves as Ω is dragged', lines[0].includes('with the absorbers') && lines.length === 8 && times.length > 5 && absorberErrors.length === 0, `${lines[0]} | ${lines.length - 1} modes | ${JSON.stringify(absorberSummary)} | ${absorberErrors.join(' | ')}`);
    await absorberContext.close();
  }

  part('design map');
  // The design map at 200 × 200 in the lower panel, computed by the page's workers (coarse
  // first) while the frames only take the cells in: timed from the click on its tab to the
  // frame that has the last cell, with the longest frame's share of the work. TANDEM_MAP_RUNS
  // fresh pages (1; scripts/bench-web.sh asks for 3: timings are noisy), the best recorded.
  {
    const runs = [];
    const mapRuns = Math.max(1, Number(process.env.TANDEM_MAP_RUNS ?? 1));
    for (let attempt = 0; attempt < mapRuns; attempt += 1) {
      const mapContext = await launch();
      const mapPage = mapContext.pages()[0] ?? (await mapContext.newPage());
      const mapErrors = [];
      watch(mapPage, mapErrors);
      let mapDone = null;
      mapPage.on('console', (message) => {
        const match = /tandem map: cells=(\d+) ms=([\d.]+) longest_frame_ms=([\d.]+) frames=(\d+) working_ms=([\d.]+) workers=(\w+)/.exec(message.text());
        if (match) {
          mapDone = {
            cells: Number(match[1]),
            ms: Number(match[2]),
            longest_frame_ms: Number(match[3]),
            frames: Number(match[4]),
            workers: match[6] === 'true',
          };
        }
      });
      await mapPage.setViewportSize({ width: 1366, height: 768 });
      await loadedReadout(mapPage, url);
      await click(mapPage, 'lower.Design map');
      for (let i = 0; i < 60 && !mapDone; i += 1) await sleep(250);
      if (attempt === 0) await mapPage.screenshot({ path: join(out, 'design-map.png') });
      runs.push({ ...mapDone, errors: mapErrors });
      await mapContext.close();
    }
    console.log(`design map in wasm: ${JSON.stringify(runs)}`);
    const whole = runs.every((r) => r.cells === 40000 && r.workers && r.errors.length === 0);
    check('the 200 × 200 design map is computed by the workers and complete on screen', whole, JSON.stringify(runs));
    const best = runs.filter((r) => r.ms !== undefined).sort((a, b) => a.ms - b.ms)[0];
    if (best) record('design_map', { ms: best.ms, longest_frame_ms: best.longest_frame_ms, frames: best.frames, runs: runs.length });
  }

  part('crash screen');
  // Whatever still stops the app shows a message and a way back, never a blank page.
  const crashContext = await launch();
  const crashPage = crashContext.pages()[0] ?? (await crashContext.newPage());
  await crashPage.goto(`${url}#tandem-test-panic`);
  const crash = await crashPage.waitForSelector('#crash.shown', { timeout: 90_000 }).catch(() => null);
  const crashText = crash ? await crashPage.textContent('#crash-message') : '';
  await crashPage.screenshot({ path: join(out, 'crash.png') });
  check('a panic shows the crash screen with its message', /test trigger/.test(crashText), crashText);
  await crashPage.click('#crash-defaults');
  await crashPage.waitForSelector('#status', { state: 'detached', timeout: 90_000 });
  await sleep(1500);
  const recovered = await crashPage.textContent('#readout');
  check('"Open the defaults" on the crash screen opens a working app', recovered === initial && !(await crashPage.isVisible('#crash')), recovered.split('\n')[0]);
  await crashContext.close();

  check('no console errors in these pages', laterErrors.length === 0, laterErrors.join(' | '));
  const foreign = requests.filter((r) => !r.startsWith(url) && !/^(data|blob|about):/.test(r));
  check('no request leaves the origin', foreign.length === 0 && requests.length > 0, foreign.join(' '));

  part('offline');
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
part(null);
sections.total = Math.round((Date.now() - runStarted) / 100) / 10;
console.log(`  (the run: ${sections.total} s)`);
record('e2e_seconds', sections);
// Every goal's figure was measured, and none is past HANG times its goal.
writeFileSync(join(out, 'timings.json'), JSON.stringify(timings, null, 2));
const goalKeys = Object.keys(goals).filter((key) => !key.startsWith('/'));
const hung = goalKeys.filter((key) => !(typeof timings[key] === 'number' && timings[key] >= 0 && timings[key] <= HANG * goals[key].goal));
check(`every timing recorded (target/e2e/timings.json), none past ${HANG}× its goal`, hung.length === 0, hung.map((key) => `${key} = ${timings[key]} (goal ${goals[key].goal})`).join(', '));
const failed = results.filter((ok) => !ok).length;
console.log(`e2e: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
