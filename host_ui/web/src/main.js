// deltaplc HMI page: WebSocket to the gateway (host_ui/deltaplc_hmi/server.py), status bar, commands
// (enabled only where the PLC's state allows them; the server and the PLC check again), jog
// (hold-to-run), auto set-up, alarms, live plots, the 3D view, task statistics, variable monitor.
import "./style.css";
import { LivePlot } from "./plots.js";
import { RobotView } from "./robot3d.js";
import { downloadRole, setupDownload } from "./download.js";  // issue 11

const $ = (id) => document.getElementById(id);
const GROUP = { Disabled: 0, Standby: 1, Homing: 2, Moving: 3, Stopping: 4, ErrorStop: 5 };

// What tests and benchmarks read (window.__hmi): counts, latencies runtime -> browser, frames.
const hmi = (window.__hmi = { status: 0, last: null, latency_ms: [], replies: [], errors: [], plotDraws: 0,
  frames3d: 0, role: null, connected: false, vars: [] });

let ws = null, nextId = 1, role = "viewer", replay = false, lastStatus = null;
const pendingVar = new Map();

const plots = {
  track: new LivePlot($("plot-track"), ["tracking error"], "mm"),
  torque: new LivePlot($("plot-torque"), ["τ1", "τ2", "τ3"], "%"),
  q: new LivePlot($("plot-q"), ["θ1", "θ2", "θ3"], "rad"),
};
const view = new RobotView($("view3d"));

function send(msg) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
}
function command(kind, extra = {}) {
  const id = nextId++;
  send({ t: "cmd", id, kind, ...extra });
  return id;
}
function varRequest(op, extra, cb) {
  const id = nextId++;
  pendingVar.set(id, cb);
  send({ t: "var", id, op, ...extra });
}

// ------------------------------------------------------------------ connection
function connect() {
  ws = new WebSocket((location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws");
  ws.onopen = () => { hmi.connected = true; setPill("sb-conn", true, "online"); };
  ws.onclose = () => {
    hmi.connected = false;
    setPill("sb-conn", false, "offline", true);
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    let batch;
    try { batch = JSON.parse(ev.data); } catch { return; }
    let tick = 0;
    for (const m of batch) if (m) m.t === "tick" ? (tick = m.n) : handle(m);
    if (tick) send({ t: "ack", n: tick });  // processed: the gateway sends the next status only then
  };
}
setInterval(() => send({ t: "hb" }), 100);  // this page's heartbeat: the runtime's deadman for auto and jog

function handle(m) {
  switch (m.t) {
    case "hello":
      role = m.role;
      hmi.role = role;
      replay = m.replay;
      $("sb-user").textContent = m.user;
      $("sb-role").textContent = m.role;
      $("replay-banner").hidden = !replay;
      downloadRole(role, replay);
      renderAlarms(m.alarms, m.history);
      break;
    case "status": onStatus(m.s); break;
    case "geometry": view.setGeometry(m.g); break;
    case "reply": {
      hmi.replies.push(m);
      const el = $("last-reply");
      el.textContent = `${m.kind}: ${m.accepted ? "accepted" : "REJECTED"}${m.error ? " (" + m.error + ")" : ""} — ${m.text}`;
      el.className = "reply " + (m.accepted ? "ok" : "err");
      break;
    }
    case "alarm": renderAlarms(m.active, null, m.a); break;
    case "var": {
      const cb = pendingVar.get(m.id);
      pendingVar.delete(m.id);
      if (cb) cb(m);
      break;
    }
    case "plan":
      hmi.plan = m;
      $("plan-preview").textContent = m.ok
        ? `before start: stroke ${fmt(m.T)} s, Af ${fmt(m.Af)}, peak torque ${fmt(Math.max(...m.peak_torque_pct), 1)} % of rated (${m.binding})`
        : `no plan: ${m.error}`;
      break;
    case "stats": showStats(m.s); break;
    case "error": hmi.errors.push(m.text); break;
  }
}

// ------------------------------------------------------------------ status
function setPill(id, on, text, bad) {
  const el = $(id);
  if (text) el.textContent = text;
  el.className = "pill" + (bad ? " bad" : on ? " on" : "");
}
const fmt = (x, d = 3) => (x === null || x === undefined ? "–" : Number(x).toFixed(d));
const vec = (p, d = 3) => (p ? "[" + p.map((x) => fmt(x, d)).join(", ") + "]" : "–");
let peakTorque = 0, lastTasks = 0;

function onStatus(s) {
  hmi.status++;
  hmi.last = s;
  const lat = Date.now() - s.sampled_utime / 1000;
  hmi.latency_ms.push(lat);
  if (hmi.latency_ms.length > 200000) hmi.latency_ms.splice(0, 100000);
  lastStatus = s;
  if (s.phase_name === "PhaseAuto") peakTorque = Math.max(peakTorque, ...s.torque_pct.map((x) => Math.abs(x ?? 0)));
  plots.track.push(s.t, [s.tracking_error_mm]);
  plots.torque.push(s.t, s.torque_pct);
  plots.q.push(s.t, s.q);
  view.update(s);
  enableButtons(s);  // at once: a button must never be enabled longer than the state allows
  domDirty = true;
}

// The text of the page: once per animation frame, for the newest status (not for every message).
let domDirty = false;
function renderStatus(s) {
  $("sb-state").textContent = s.state_name;
  $("sb-phase").textContent = s.phase_name;
  setPill("sb-power", s.power_on);
  setPill("sb-homed", s.homed);
  setPill("sb-ready", s.ready);
  setPill("sb-estop", false, s.soft_estop ? "e-stop (HMI)" : "e-stop", s.estop);
  $("sb-error").textContent = s.error_id ? s.error_name : s.cmd_error_id ? "last cmd: " + s.cmd_error_name : "none";
  $("sb-picks").textContent = s.picks;
  $("sb-stroke").textContent = s.stroke_time_s ? fmt(s.stroke_time_s) + " s" : "–";
  $("sb-track").textContent = fmt(s.tracking_error_mm, 2) + " mm";
  $("plc-p1").textContent = vec(s.p1);
  $("plc-p2").textContent = vec(s.p2);
  $("plan-t").textContent = s.stroke_time_s ? fmt(s.stroke_time_s) + " s" : "–";
  $("plan-af").textContent = s.plan_af ? fmt(s.plan_af) : "–";
  $("peak-torque").textContent = peakTorque ? fmt(peakTorque, 1) + " % (auto, seen here)" : "–";
  $("pos").textContent = vec(s.pos);
  if (performance.now() - lastTasks > 500) {
    lastTasks = performance.now();
    renderTasks(s);
  }
}

// Which commands the state allows (the PLC's F_CmdStateError rules, plc/README.md); the PLC decides.
function allowed(s) {
  const st = s ? s.state : -1;
  return {
    power_on: st === GROUP.Disabled && !s.power_on,
    power_off: !!(s && s.power_on),
    home: st === GROUP.Standby,
    auto: st === GROUP.Standby && s.homed && s.ready,
    stop: st === GROUP.Homing || st === GROUP.Moving || st === GROUP.Stopping,
    reset: st === GROUP.ErrorStop,
    estop: !!s,
    jog: st === GROUP.Standby || (st === GROUP.Moving && s.phase_name === "PhaseManual"),
    teach: !!(s && s.homed),
  };
}
function enableButtons(s) {
  const can = role === "operator" || role === "engineer";
  const a = allowed(s);
  for (const b of document.querySelectorAll("button[data-cmd]")) b.disabled = !can || replay || !a[b.dataset.cmd];
  for (const b of document.querySelectorAll("button.jog")) if (!b.classList.contains("held")) b.disabled = !can || replay || !a.jog;
  $("btn-teach1").disabled = $("btn-teach2").disabled = !can || replay || !a.teach;
}

function renderTasks(s) {
  const tb = $("tasks").tBodies[0];
  tb.innerHTML = s.tasks.map((t) => `<tr><td>${t.name}</td><td>${t.cycles}</td><td>${t.overruns}</td>
    <td>${fmt(t.exec_p50_us, 1)} µs</td><td>${fmt(t.exec_p99_us, 1)} µs</td><td>${fmt(t.exec_max_us, 1)} µs</td>
    <td>${fmt(t.jitter_p99_us, 1)} µs</td></tr>`).join("");
  const b = s.bridge;
  const lat = hmi.latency_ms.slice(-100).sort((x, y) => x - y);
  $("link-stats").textContent = `status ${s.status_rate_hz} Hz, #${s.seq}; latency runtime→page median ${fmt(lat[lat.length >> 1], 1)} ms; ` +
    `bridge: commands ${b.rx_commands}, malformed ${b.rx_malformed}, replayed ${b.rx_replayed}, flood ${b.rx_flood}, ` +
    `snapshots dropped ${b.snapshots_dropped}; auto owner ${s.auto_owner || "–"} (deadman ${s.deadman_ms} ms)`;
}
function showStats(g) { hmi.gateway = g; }

// ------------------------------------------------------------------ alarms
const history = [];
function renderAlarms(active, hist, ev) {
  if (hist) history.splice(0, history.length, ...hist);
  if (ev) history.push(ev);
  const tb = $("alarms").tBodies[0];
  tb.innerHTML = "";
  for (const a of active || []) {
    const tr = document.createElement("tr");
    tr.className = a.acked ? "alarm-acked" : "alarm-active";
    tr.innerHTML = `<td>${a.id}</td><td>${a.text}</td><td>${a.active ? "active" : "cleared"}${a.acked ? ", acknowledged" : ""}</td>`;
    const td = document.createElement("td");
    if (!a.acked) {
      const b = document.createElement("button");
      b.textContent = "Ack";
      b.className = "ack";
      b.disabled = !(role === "operator" || role === "engineer") || replay;
      b.onclick = () => command("ack_alarm", { alarm: a.id });
      td.appendChild(b);
    }
    tr.appendChild(td);
    tb.appendChild(tr);
  }
  $("alarm-history").tBodies[0].innerHTML = history.slice(-100).reverse().map((h) =>
    `<tr><td>${new Date(h.utime / 1000).toLocaleTimeString()}</td><td>${h.id}</td><td>${h.event}</td><td>${h.text}${h.by ? " (" + h.by + ")" : ""}</td></tr>`).join("");
}

// ------------------------------------------------------------------ commands
const num = (id) => $(id).value.trim();
function autoParams() {
  return {
    p1: [num("p1x"), num("p1y"), num("p1z")], p2: [num("p2x"), num("p2y"), num("p2z")],
    height: num("height"), period: $("optimal").checked ? "optimal" : num("period"), dwell: num("dwell"),
    cycles: Number(num("cycles")), use_taught: $("use-taught").checked,
  };
}
for (const b of document.querySelectorAll("button[data-cmd]"))
  b.addEventListener("click", () => command(b.dataset.cmd, b.dataset.cmd === "auto" ? autoParams() : {}));
$("btn-plan").onclick = () => {
  const p = autoParams();
  send({ t: "plan", id: nextId++, p1: p.p1, p2: p.p2, height: p.height });
};
$("btn-teach1").onclick = () => command("teach", { slot: 1 });
$("btn-teach2").onclick = () => command("teach", { slot: 2 });

// Jog, hold-to-run: repeated every 100 ms while held; released (or the page gone) ends it.
let jogTimer = null, jogBtn = null;
function jogStart(b) {
  if (b.disabled || jogTimer) return;
  jogBtn = b;
  b.classList.add("held");
  const msg = { mode: $("jog-mode").value, axis: Number(b.dataset.axis), velocity: String(Number(b.dataset.dir) * Number(num("jog-vel"))) };
  command("jog", msg);
  jogTimer = setInterval(() => command("jog", msg), 100);
}
function jogEnd() {
  if (!jogTimer) return;
  clearInterval(jogTimer);
  jogTimer = null;
  jogBtn.classList.remove("held");
  command("jog_stop");
}
for (const b of document.querySelectorAll("button.jog")) {
  b.addEventListener("pointerdown", () => jogStart(b));
  b.addEventListener("pointerup", jogEnd);
  b.addEventListener("pointerleave", jogEnd);
}
window.addEventListener("blur", jogEnd);

// ------------------------------------------------------------------ variables
const watch = new Map();
// Values are program data (a STRING or WSTRING may hold '<', '&' ...): text, never markup.
function cells(tr, texts) {
  for (const t of texts) {
    const td = document.createElement("td");
    td.textContent = t;
    tr.appendChild(td);
  }
}
$("var-browse").onclick = () => varRequest("list", { filter: $("var-filter").value, offset: 0, limit: 200 }, (m) => {
  $("var-total").textContent = m.ok ? `${m.total} variables match (first ${m.vars.length} shown)` : m.error;
  hmi.vars = m.vars;
  const tb = $("var-list").tBodies[0];
  tb.innerHTML = "";
  for (const v of m.vars) {
    const tr = document.createElement("tr");
    cells(tr, [v.name, v.type, v.value]);
    tr.style.cursor = "pointer";
    tr.onclick = () => { watch.set(v.name, v); renderWatch(); };
    tb.appendChild(tr);
  }
});
function renderWatch() {
  const tb = $("watch").tBodies[0];
  tb.innerHTML = "";
  const eng = role === "engineer" && !replay;
  for (const [name, v] of watch) {
    const tr = document.createElement("tr");
    cells(tr, [name, v.value, v.forced ? "FORCED" : ""]);
    tr.children[1].className = "val";
    const td = document.createElement("td");
    const inp = document.createElement("input");
    inp.placeholder = "value";
    inp.disabled = !eng;
    const mk = (label, op) => {
      const b = document.createElement("button");
      b.textContent = label;
      b.disabled = !eng;
      b.onclick = () => varRequest(op, { names: [name], values: [op === "unforce" ? "" : inp.value] }, varAnswer);
      return b;
    };
    td.append(inp, mk("Write", "write"), mk("Force", "force"), mk("Unforce", "unforce"));
    const rm = document.createElement("button");
    rm.textContent = "×";
    rm.onclick = () => { watch.delete(name); renderWatch(); };
    td.append(rm);
    tr.appendChild(td);
    tb.appendChild(tr);
  }
}
function varAnswer(m) {
  $("var-reply").textContent = m.ok ? "ok" : m.error;
  $("var-reply").className = "reply " + (m.ok ? "ok" : "err");
  for (const v of m.vars || []) if (watch.has(v.name)) watch.set(v.name, v);
  renderWatch();
}
setInterval(() => {
  if (!watch.size) return;
  varRequest("read", { names: [...watch.keys()] }, (m) => {
    if (!m.ok) return;
    for (const v of m.vars) if (watch.has(v.name)) watch.set(v.name, v);
    const rows = $("watch").tBodies[0].rows;
    let i = 0;
    for (const v of watch.values()) if (rows[i]) {
      rows[i].cells[1].textContent = v.value;
      rows[i++].cells[2].textContent = v.forced ? "FORCED" : "";
    }
  });
}, 500);
setInterval(() => send({ t: "stats" }), 1000);

// ------------------------------------------------------------------ drawing: once per frame
let last3d = 0;
hmi.plotMs = 0;
hmi.view3dMs = 0;
hmi.rafFrames = 0;
function frame() {
  hmi.rafFrames++;
  if (domDirty && lastStatus) {
    domDirty = false;
    renderStatus(lastStatus);
  }
  const t0 = performance.now();
  for (const p of Object.values(plots)) if (p.frame()) hmi.plotDraws++;
  const t1 = performance.now();
  hmi.plotMs = 0.9 * hmi.plotMs + 0.1 * (t1 - t0);  // cost per frame (EMA), for the benchmark
  // the 3D view at most 30 frames per second and only when a new pose came (software WebGL is costly)
  if (t1 - last3d >= 33 && view.render()) {
    last3d = performance.now();
    hmi.view3dMs = 0.9 * hmi.view3dMs + 0.1 * (last3d - t1);
  }
  hmi.frames3d = view.frames;
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
connect();
setupDownload();
downloadRole("viewer", false);  // disabled until the server says who this is
