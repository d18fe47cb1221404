// The browser side of page_test.py: opens the page, checks that the session's pictures
// load, change after new scans (live through the events stream, and by polling when that
// stream is unavailable), that the status shows, and that the console stays clean.
'use strict';

const path = require('path');
const { chromium } = require(process.env.SCEAM_PLAYWRIGHT);

const origin = `http://127.0.0.1:${process.env.SCEAM_PORT}`;
const session = process.env.SCEAM_SESSION;
const batches = require(process.env.SCEAM_BATCHES);
const artifacts = process.env.SCEAM_ARTIFACTS;

const failures = [];
function check(condition, message) {
  if (!condition) failures.push(message);
}

async function postScans(scans) {
  const response = await fetch(`${origin}/v1/sessions/${session}/scans`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ scans }),
  });
  if (response.status !== 200) throw new Error(`scans: ${response.status} ${await response.text()}`);
  return (await response.json()).revision;
}

// A digest of a picture's decoded pixels, read back through a canvas.
function pixelDigest(page, id) {
  return page.evaluate((imageId) => {
    const image = document.getElementById(imageId);
    const canvas = document.createElement('canvas');
    canvas.width = image.naturalWidth;
    canvas.height = image.naturalHeight;
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let hash = 0;
    for (let i = 0; i < data.length; i += 7) hash = (hash * 31 + data[i]) >>> 0;
    return `${canvas.width}x${canvas.height}:${hash}`;
  }, id);
}

function picturesAt(page, revision) {
  return page.waitForFunction((wanted) => ['map-image', 'mesh-image'].every((id) => {
    const image = document.getElementById(id);
    return image.complete && image.naturalWidth > 0 && image.dataset.revision === String(wanted);
  }), revision, { timeout: 0, polling: 100 });
}

// Opens the page, follows the list to the session, and checks one update after new scans.
async function watchOneUpdate(browser, label, scans, { blockEvents }) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
  const errors = [];
  const external = [];
  page.on('console', (message) => {
    if (message.type() !== 'error') return;
    // The blocked stream's own 404 is the point of the fallback run.
    if (blockEvents && /404/.test(message.text())) return;
    errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.route('**/*', (route) => {
    const url = new URL(route.request().url());
    if (url.origin !== origin) {
      external.push(url.href);
      return route.abort();
    }
    if (blockEvents && url.pathname.endsWith('/events')) {
      return route.fulfill({ status: 404, contentType: 'application/problem+json', body: '{}' });
    }
    return route.continue();
  });

  await page.goto(`${origin}/`);
  const row = page.locator(`tr[data-session="${session}"]`);
  await row.waitFor({ timeout: 0 });
  await row.click();

  const before = Number(await (await fetch(`${origin}/v1/sessions/${session}`)).json().then((s) => s.revision));
  await page.waitForFunction((r) => document.getElementById('status-revision').textContent === String(r),
    before, { timeout: 0, polling: 100 });
  await picturesAt(page, before);
  const wantLive = blockEvents ? 'polling' : 'live (events)';
  await page.waitForFunction((text) => document.getElementById('status-live').textContent.startsWith(text),
    wantLive, { timeout: 0, polling: 100 });
  const mapBefore = await pixelDigest(page, 'map-image');
  const meshBefore = await pixelDigest(page, 'mesh-image');
  check(!mapBefore.startsWith('0x0'), `${label}: the map has no pixels`);

  const after = await postScans(scans);
  await page.waitForFunction((r) => document.getElementById('status-revision').textContent === String(r),
    after, { timeout: 0, polling: 100 });
  await picturesAt(page, after);
  check((await pixelDigest(page, 'map-image')) !== mapBefore, `${label}: the map did not change`);
  // The mesh follows the polygon map, which a room seen whole from the first scan may keep:
  // it must reload at the new revision (above), its pixels need not differ.
  const meshChanged = (await pixelDigest(page, 'mesh-image')) !== meshBefore;

  const status = await page.evaluate(() => Object.fromEntries(
    ['revision', 'status', 'scans', 'area', 'viewpoints', 'live'].map((k) => [k, document.getElementById(`status-${k}`).textContent])));
  const summary = await (await fetch(`${origin}/v1/sessions/${session}`)).json();
  check(status.scans === String(summary.scan_count), `${label}: scans ${status.scans} != ${summary.scan_count}`);
  check(status.status === 'mapping', `${label}: status ${status.status}`);
  check(/^\d+\.\d m²$/.test(status.area), `${label}: free area ${status.area}`);
  await page.waitForFunction(() => Number(document.getElementById('status-viewpoints').textContent) > 0,
    null, { timeout: 0, polling: 100 });
  for (const link of ['download-geojson', 'download-map', 'download-ply', 'download-export']) {
    const href = await page.getAttribute(`#${link}`, 'href');
    const response = await fetch(new URL(href, origin));
    check(response.status === 200, `${label}: ${link} ${href} answered ${response.status}`);
  }
  await page.screenshot({ path: path.join(artifacts, `page-${label}.png`), fullPage: true });
  check(errors.length === 0, `${label}: console errors: ${errors.join(' | ')}`);
  check(external.length === 0, `${label}: requests off the daemon: ${external.join(' ')}`);
  console.log(`${label}: revision ${before} -> ${after}, mesh pixels changed: ${meshChanged}, status ${JSON.stringify(status)}`);
  await page.close();
}

(async () => {
  const browser = await chromium.launch({
    executablePath: process.env.SCEAM_CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
  });
  try {
    await watchOneUpdate(browser, 'events', batches[0], { blockEvents: false });
    await watchOneUpdate(browser, 'polling', batches[1], { blockEvents: true });
  } catch (error) {
    failures.push(String(error && error.stack || error));
  } finally {
    await browser.close();
  }
  if (failures.length) {
    for (const failure of failures) console.error(`FAIL ${failure}`);
    process.exit(1);
  }
  console.log(`page test passed; screenshots in ${artifacts}`);
})();
