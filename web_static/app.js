// The sceamd page: lists sessions, shows one with its map and mesh renders updating live.
// Live updates come from the session's server-sent events; a daemon without that route
// (or with every stream taken) is polled for the session's revision instead.
'use strict';

const PICTURE = { width: 640, height: 480 };
const POLL_MS = 1500;

const $ = (id) => document.getElementById(id);

const state = {
  sessionId: null,
  revision: null,
  planId: 0,  // the map shows the last plan's goals, so a new plan is a new map picture
  mapSource: 'none',
  events: null,
  poller: null,
  listTimer: null,
};

function sessionFromHash() {
  const match = location.hash.match(/^#\/sessions\/([A-Za-z0-9_-]{1,64})$/);
  return match ? match[1] : null;
}

async function getJson(path) {
  const response = await fetch(path, { headers: { Accept: 'application/json' } });
  if (!response.ok) throw new Error(`${path}: ${response.status}`);
  return response.json();
}

// ---------------------------------------------------------------------------------------
// The list

async function refreshList() {
  const body = $('sessions');
  try {
    const { sessions } = await getJson('/v1/sessions');
    if (sessions.length === 0) {
      body.innerHTML = '<tr><td colspan="6">no sessions yet</td></tr>';
      return;
    }
    body.replaceChildren(...sessions.map((s) => {
      const row = document.createElement('tr');
      row.dataset.session = s.id;
      for (const value of [s.name || '(unnamed)', s.id, s.status, s.revision, s.scan_count,
        s.free_area_m2.toFixed(1)]) {
        const cell = document.createElement('td');
        cell.textContent = value;
        row.append(cell);
      }
      row.addEventListener('click', () => { location.hash = `#/sessions/${s.id}`; });
      return row;
    }));
  } catch (error) {
    body.innerHTML = '<tr><td colspan="6">cannot reach sceamd</td></tr>';
  }
}

// ---------------------------------------------------------------------------------------
// One session

function base() { return `/v1/sessions/${state.sessionId}`; }

function meshUrl() {
  const query = new URLSearchParams({
    layer: $('layer').value,
    width: PICTURE.width,
    height: PICTURE.height,
    azimuth: $('azimuth').value,
    elevation: $('elevation').value,
  });
  return `${base()}/render/mesh.png?${query}`;
}

function mapUrl() {
  return `${base()}/render/map.png?width=${PICTURE.width}&height=${PICTURE.height}&p=${state.planId}`;
}

// Loads the picture off screen and swaps it in when it has decoded, so the old one stays
// visible meanwhile. `revision` only makes the URL differ per revision; the server answers
// from its per-revision cache.
function showPicture(image, url, revision, onError) {
  const next = new Image();
  const src = `${url}&r=${revision}`;
  next.onload = () => {
    image.src = next.src;
    image.dataset.revision = String(revision);
    image.dataset.loads = String(Number(image.dataset.loads || 0) + 1);
  };
  next.onerror = () => onError && onError();
  next.src = src;
}

function refreshPictures() {
  showPicture($('map-image'), mapUrl(), state.revision);
  if (state.mapSource === 'none') {
    $('mesh-note').textContent = 'no map yet: the mesh appears with a floor plan or scans';
    return;
  }
  $('mesh-note').textContent = '';
  showPicture($('mesh-image'), meshUrl(), state.revision, () => {
    $('mesh-note').textContent = `no ${$('layer').value} mesh at this revision`;
  });
}

async function refreshViewpoints() {
  if (state.mapSource === 'none') {
    $('status-viewpoints').textContent = '0';
    return;
  }
  try {
    const viewpoints = await getJson(`${base()}/viewpoints`);
    $('status-viewpoints').textContent = String(viewpoints.viewpoints.length);
  } catch (error) {
    $('status-viewpoints').textContent = '–';
  }
}

async function refreshSession() {
  let session;
  try {
    session = await getJson(base());
  } catch (error) {
    $('status-status').textContent = 'not found';
    return;
  }
  $('session-title').textContent = `${session.name || 'session'} · ${session.id}`;
  $('status-status').textContent = session.status;
  $('status-scans').textContent = String(session.scan_count);
  $('status-area').textContent = `${session.free_area_m2.toFixed(1)} m²`;
  if (session.revision !== state.revision) {
    state.revision = session.revision;
    state.mapSource = session.map_source;
    $('status-revision').textContent = String(session.revision);
    refreshPictures();
    refreshViewpoints();
  }
}

function goalPosition(goal) {
  const p = goal.position || goal;
  const x = Array.isArray(p) ? p[0] : p.x;
  const y = Array.isArray(p) ? p[1] : p.y;
  return typeof x === 'number' ? `(${x.toFixed(2)}, ${y.toFixed(2)})` : '';
}

function showPlan(plan) {
  $('status-plan').textContent =
    `#${plan.plan_id} ${plan.strategy || ''} ${plan.status || ''} (revision ${plan.revision})`;
  $('status-done').textContent = plan.done ? 'yes' : 'no';
  if (plan.plan_id && plan.plan_id !== state.planId) {
    state.planId = plan.plan_id;
    if (state.revision !== null) showPicture($('map-image'), mapUrl(), state.revision);
  }
  const goals = plan.goals || [];
  $('goals').replaceChildren(...(goals.length ? goals : [null]).map((goal) => {
    const item = document.createElement('li');
    if (goal === null) {
      item.className = 'muted';
      item.textContent = 'none';
    } else {
      item.textContent = `goal ${goal.id ?? ''} ${goalPosition(goal)}`;
    }
    return item;
  }));
}

function startPolling(reason) {
  $('status-live').textContent = `polling (${reason})`;
  if (!state.poller) state.poller = setInterval(refreshSession, POLL_MS);
}

function subscribe() {
  if (typeof EventSource === 'undefined') {
    startPolling('no EventSource');
    return;
  }
  let greeted = false;
  const events = new EventSource(`${base()}/events`);
  state.events = events;
  events.addEventListener('hello', () => {
    greeted = true;
    $('status-live').textContent = 'live (events)';
    refreshSession();
  });
  events.addEventListener('revision', refreshSession);
  events.addEventListener('goal', refreshSession);
  events.addEventListener('plan', (event) => showPlan(JSON.parse(event.data)));
  events.addEventListener('done', () => { $('status-done').textContent = 'yes'; });
  events.addEventListener('closed', () => {
    events.close();
    $('status-status').textContent = 'deleted';
    $('status-live').textContent = '–';
  });
  events.onerror = () => {
    // Before the greeting the route is missing or full: poll. After it, EventSource
    // reconnects by itself (resuming after the last event id).
    if (!greeted) {
      events.close();
      startPolling('events unavailable');
    }
  };
}

function setDownloads() {
  const id = state.sessionId;
  $('download-geojson').href = `${base()}/polygon`;
  $('download-geojson').download = `${id}-polygon.geojson`;
  $('download-map').href = `${base()}/occupancy?format=zip`;
  $('download-map').download = `${id}-map.zip`;
  $('download-ply').href = `${base()}/mesh?format=ply`;
  $('download-ply').download = `${id}-mesh.ply`;
  $('download-export').href = `${base()}/export`;
  $('download-export').download = `${id}.jsonl`;
}

function leaveSession() {
  if (state.events) state.events.close();
  if (state.poller) clearInterval(state.poller);
  Object.assign(state, { sessionId: null, revision: null, planId: 0, mapSource: 'none', events: null, poller: null });
}

function route() {
  leaveSession();
  const id = sessionFromHash();
  $('list-view').hidden = id !== null;
  $('session-view').hidden = id === null;
  if (state.listTimer) clearInterval(state.listTimer);
  state.listTimer = null;
  if (id === null) {
    refreshList();
    state.listTimer = setInterval(refreshList, 2000);
    return;
  }
  state.sessionId = id;
  setDownloads();
  refreshSession();
  subscribe();
}

for (const control of ['layer', 'azimuth', 'elevation']) {
  $(control).addEventListener('change', () => {
    if (state.sessionId && state.mapSource !== 'none') {
      showPicture($('mesh-image'), meshUrl(), state.revision, () => {
        $('mesh-note').textContent = `no ${$('layer').value} mesh at this revision`;
      });
    }
  });
}
window.addEventListener('hashchange', route);
route();
