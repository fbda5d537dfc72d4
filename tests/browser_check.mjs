// Renders a report's index.html in headless Chromium through the DevTools protocol (Node's own
// WebSocket, no npm package) and fails on what a reader would meet as a broken page: a console
// error, an uncaught exception, a resource that did not load, an image without pixels, a link to
// an anchor that does not exist. Saves a screenshot of the first screen of a laptop (1366 x 768).
//
//   node --experimental-websocket tests/browser_check.mjs REPORT/index.html REPORT/first-screen.png
//
// Exit 0: clean; 1: problems, one per line on stderr; 2: the browser could not be driven.
// CHROMIUM names the browser binary (default: chromium).
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [page, screenshot] = process.argv.slice(2);
if (!page || !screenshot) {
  console.error('usage: browser_check.mjs INDEX.html SCREENSHOT.png');
  process.exit(2);
}
const profile = mkdtempSync(join(tmpdir(), 'railvv-chromium-'));
const browser = spawn(process.env.CHROMIUM || 'chromium', [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  `--user-data-dir=${profile}`, '--remote-debugging-port=0', '--window-size=1366,768', 'about:blank',
], { stdio: 'ignore' });

// Closing the browser over the protocol lets it shut its helper processes down before the
// profile they write into is removed; a kill is the fallback.
let close_browser = async () => {};
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const exited = new Promise((r) => browser.on('exit', r));

async function finish(code, lines = []) {
  for (const line of lines) console.error(line);
  await Promise.race([close_browser(), sleep(2000)]);
  if (browser.exitCode === null && browser.signalCode === null) {
    await Promise.race([exited, sleep(3000)]);
    browser.kill();
    await Promise.race([exited, sleep(2000)]);
  }
  try {
    rmSync(profile, { recursive: true, force: true, maxRetries: 20, retryDelay: 100 });
  } catch {
    // a profile left in the temporary folder is only untidy
  }
  process.exit(code);
}
setTimeout(() => finish(2, ['browser_check: no result within 60 s']), 60000).unref();
browser.on('error', (e) => finish(2, [`browser_check: cannot start the browser: ${e.message}`]));

// Chromium writes the port it chose into the profile once it listens.
async function devtools_port() {
  const file = join(profile, 'DevToolsActivePort');
  for (let i = 0; i < 300; ++i) {
    if (existsSync(file)) {
      const port = readFileSync(file, 'utf8').split('\n')[0];
      if (port) return port;
    }
    await sleep(100);
  }
  throw new Error('the browser did not open its DevTools port');
}

async function main() {
  const port = await devtools_port();
  const targets = await (await fetch(`http://127.0.0.1:${port}/json/list`)).json();
  const target = targets.find((t) => t.type === 'page');
  if (!target) throw new Error('no page target');
  const ws = new WebSocket(target.webSocketDebuggerUrl);
  await new Promise((ok, fail) => { ws.onopen = ok; ws.onerror = () => fail(new Error('websocket')); });

  let next = 0;
  const pending = new Map();
  const listeners = new Map();
  ws.onmessage = (m) => {
    const msg = JSON.parse(m.data);
    if (msg.id !== undefined) {
      const p = pending.get(msg.id);
      pending.delete(msg.id);
      msg.error ? p.fail(new Error(`${p.method}: ${msg.error.message}`)) : p.ok(msg.result);
    } else {
      for (const f of listeners.get(msg.method) || []) f(msg.params);
    }
  };
  const send = (method, params = {}) => new Promise((ok, fail) => {
    const id = ++next;
    pending.set(id, { ok, fail, method });
    ws.send(JSON.stringify({ id, method, params }));
  });
  const on = (method, f) => listeners.set(method, [...(listeners.get(method) || []), f]);
  close_browser = () => send('Browser.close').catch(() => {});

  const problems = [];
  on('Runtime.consoleAPICalled', (p) => {
    if (p.type === 'error' || p.type === 'assert') {
      problems.push(`console ${p.type}: ${p.args.map((a) => a.value ?? a.description).join(' ')}`);
    }
  });
  on('Runtime.exceptionThrown', (p) => problems.push(`exception: ${p.exceptionDetails.exception?.description ?? p.exceptionDetails.text}`));
  on('Log.entryAdded', (p) => {
    if (p.entry.level === 'error') problems.push(`console error: ${p.entry.text} ${p.entry.url ?? ''}`.trim());
  });
  const loaded = new Promise((ok) => on('Page.loadEventFired', ok));

  for (const domain of ['Runtime', 'Log', 'Page']) await send(`${domain}.enable`);
  await send('Emulation.setDeviceMetricsOverride', { width: 1366, height: 768, deviceScaleFactor: 1, mobile: false });
  await send('Page.navigate', { url: pathToFileURL(resolve(page)).href });
  await loaded;
  const { result } = await send('Runtime.evaluate', {
    returnByValue: true,
    expression: `({
      broken_images: [...document.images].filter((i) => !i.complete || i.naturalWidth === 0)
                                         .map((i) => i.currentSrc || i.src),
      dead_anchors: [...document.querySelectorAll('a[href^="#"]')]
                      .filter((a) => !document.getElementById(decodeURIComponent(a.hash.slice(1))))
                      .map((a) => a.getAttribute('href')),
      images: document.images.length,
    })`,
  });
  for (const src of result.value.broken_images) problems.push(`image without pixels: ${src}`);
  for (const href of [...new Set(result.value.dead_anchors)]) problems.push(`link to a missing anchor: ${href}`);
  const shot = await send('Page.captureScreenshot', { format: 'png' });
  writeFileSync(screenshot, Buffer.from(shot.data, 'base64'));
  console.log(`browser_check: ${result.value.images} images, ${problems.length} problems; screenshot ${screenshot}`);
  finish(problems.length ? 1 : 0, problems);
}

main().catch((e) => finish(2, [`browser_check: ${e.message}`]));
