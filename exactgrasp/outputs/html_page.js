// The teaching page's script (exactgrasp html): the point l held exactly, the exact verdict,
// and the views that follow it. Exact (html_exact.js) decides; Number copies only draw.
"use strict";
const D = JSON.parse(document.getElementById("exactgrasp-data").textContent);
const X = D.exact;
const n = D.fingers.length;
const E = Exact;
const CONFIG = {displaylogo: false, responsive: true};
const T = E.fromJSON;

// ------------------------------------------------------------------ the exact model
const F = X.fingers.map(f => ({label: f.label, L: T(f.length), inv: T(f.inv_length),
                               start: f.start.map(T), d: f.d.map(T)}));
const H = X.hyperplanes.map(h => ({label: h.label, normal: h.normal.map(T), offset: T(h.offset),
                                   support: h.support}));
const HIDX = new Map(H.map((h, j) => [h.label, j]));
// each cone edge's wrench (v, r x v) with r = r_0i + s_i d_i: torque = r_0i x v + s_i (d_i x v)
const cross = (a, b) => E.sub(E.mul(a[0], b[1]), E.mul(a[1], b[0]));
const COLS = X.columns.map(c => {
  const v = c.v.map(T), f = F[c.finger];
  return {finger: c.finger, v: v, tau0: cross(f.start, v), tau1: cross(f.d, v)};
});
const ANCHORS = new Map(X.anchors.map(a => [a.key, a]));

function g(h, l) {  // g_j(l) = normal_j . l + offset_j (a positive multiple of the unit form)
  let v = h.offset;
  for (let i = 0; i < n; i++) v = E.add(v, E.mul(h.normal[i], l[i]));
  return v;
}

// The wrenches span R^3: some 3x3 minor of the columns (v_x, v_y, torque) is not zero.
function rank3(l) {
  const tau = COLS.map(c => E.add(c.tau0, E.mul(E.mul(l[c.finger], F[c.finger].inv), c.tau1)));
  const m = COLS.length;
  const minor = (a, b) => E.sub(E.mul(COLS[a].v[0], COLS[b].v[1]), E.mul(COLS[a].v[1], COLS[b].v[0]));
  for (let a = 0; a < m; a++) for (let b = a + 1; b < m; b++) for (let c = b + 1; c < m; c++) {
    const det = E.add(E.sub(E.mul(tau[a], minor(b, c)), E.mul(tau[b], minor(a, c))),
                      E.mul(tau[c], minor(a, b)));
    if (det.size > 0) return true;
  }
  return false;
}

// Force closure: a strictly positive balancing force exists (the span vectors on a P_j, and every
// pair q, r with g_q > 0 > g_r combined to zero moment, together use every cone edge) and the
// wrenches span R^3. The same answer as epsilon.grasp_epsilon's status "force closure".
function forceClosure(l, signs) {
  const used = new Set(), pos = signs.includes(1), negs = signs.includes(-1);
  H.forEach((h, j) => {
    if (signs[j] === 0 || (pos && negs)) h.support.forEach(k => used.add(k));
  });
  return used.size === COLS.length && rank3(l);
}

// The three-valued verdict (html_exact.verdict, exactly): held | boundary | not-held.
function exactVerdict(l) {
  const box = l.every((x, i) => E.sign(x) >= 0 && E.cmp(x, F[i].L) <= 0);
  if (!box) return {kind: "not-held", reasons: ["box"], pieces: [], signs: [], gs: []};
  const gs = H.map(h => g(h, l)), signs = gs.map(E.sign);
  const pieces = X.pieces.filter(p => {
    const sq = signs[HIDX.get(p.q)], sr = signs[HIDX.get(p.r)];
    return p.side === 1 ? sq >= 0 && sr <= 0 : sq <= 0 && sr >= 0;
  }).map(p => p.name);
  const pos = signs.includes(1), negs = signs.includes(-1);
  if (H.length < 2 || !(signs.some(s => s <= 0) && signs.some(s => s >= 0))) {
    return {kind: "not-held", reasons: [pos ? "all:+" : "all:-"], pieces, signs, gs};
  }
  const reasons = [];
  l.forEach((x, i) => { if (E.sign(x) === 0 || E.cmp(x, F[i].L) === 0) reasons.push("end:" + F[i].label); });
  if (!pos || !negs) H.forEach((h, j) => { if (signs[j] === 0) reasons.push("plane:" + h.label); });
  if (!forceClosure(l, signs)) reasons.push("epsilon:0");
  return {kind: reasons.length ? "boundary" : "held", reasons, pieces, signs, gs};
}

// ------------------------------------------------------------------ words and numbers
const SUP = {"0": "\u2070", "1": "\u00b9", "2": "\u00b2", "3": "\u00b3", "4": "\u2074",
             "5": "\u2075", "6": "\u2076", "7": "\u2077", "8": "\u2078", "9": "\u2079",
             "+": "\u207a", "-": "\u207b"};
const SUB = s => String(s).replace(/[0-9]/g, c => String.fromCharCode(0x2080 + Number(c)));
const pieceText = name => {
  const m = /^V\^(\d)_(\d+)$/.exec(name);
  return m ? "V" + SUP[m[1]] + SUB(m[2]) : name;
};
// a rounded copy for reading; never "-0.000": an exact zero is 0, a tiny value keeps its sign
function fmt(x, exact) {
  const s = exact === undefined ? Math.sign(x) : E.sign(exact);
  if (s === 0) return "0";
  const t = Math.abs(x).toFixed(3);
  const body = Number(t) === 0 ? Math.abs(x).toExponential(1) : t;
  return (s < 0 ? "\u2212" : "") + body;
}
const REASON = {
  "box": () => "l is outside the box 0 \u2264 l \u2264 L",
  "all:+": () => "every g\u2c7c(l) > 0: no internal force in the cones has zero moment",
  "all:-": () => "every g\u2c7c(l) < 0: no internal force in the cones has zero moment",
  "end": k => "the finger on edge " + k + " is at an end of its edge (a vertex)",
  "plane": j => "on P" + SUB(j) + " (g" + SUB(j) + " = 0), which bounds the GFPR here",
  "epsilon": () => "\u03b5 = 0: no force closure (the balancing forces leave a cone edge unused)",
};
const reasonText = r => {
  if (REASON[r]) return REASON[r]();
  const [a, b] = r.split(":");
  return REASON[a](b);
};
const VERDICT_TEXT = {"held": "held with a margin", "boundary": "on the boundary: zero margin",
                      "not-held": "not held"};

// ------------------------------------------------------------------ the state
const state = {l: X.anchors[0].l.map(T), text: X.anchors[0].exact.slice(), anchor: X.anchors[0].key};
const inputs = D.fingers.map(f => document.querySelector('input[data-finger="' + f.label + '"]'));
const sliders = D.fingers.map(f => document.querySelector('input[data-slider="' + f.label + '"]'));
const errorBox = document.getElementById("input-error");

function setFinger(i, q, text) {
  state.l[i] = E.rational(q);
  state.text[i] = text;
  state.anchor = null;
}

// A typed value, on change: exact, and on the edge, else refused with a message (l kept).
function onTyped(i) {
  const t = inputs[i].value.trim();
  if (t === state.text[i]) return;
  const name = "l" + SUB(D.fingers[i].label);
  try {
    const q = E.parseUser(t);
    if (E.qsign(q) < 0 || E.cmp(E.rational(q), F[i].L) > 0) {
      throw new Error(name + " = " + t + " is off its edge: 0 \u2264 " + name + " \u2264 " +
                      D.fingers[i].length_text);
    }
    setFinger(i, q, t);
    errorBox.textContent = "";
    inputs[i].removeAttribute("aria-invalid");
    update();
  } catch (e) {
    errorBox.textContent = (e.message.startsWith(name) ? "" : name + ": ") + e.message;
    inputs[i].setAttribute("aria-invalid", "true");
  }
}

// The slider sets a multiple of 1/1000 (its step) between 0 and floor(1000 L_i)/1000.
function onSlid(i) {
  const k = BigInt(Math.round(Number(sliders[i].value) * 1000));
  const q = E.Q(k, 1000n);
  const t = (Number(k) / 1000).toFixed(3).replace(/\.?0+$/, "");
  inputs[i].value = t;
  setFinger(i, q, t);
  errorBox.textContent = "";
  update();
}

function snap(key) {
  const a = ANCHORS.get(key);
  state.l = a.l.map(T);
  state.text = a.exact.slice();
  state.anchor = key;
  errorBox.textContent = "";
  update();
}

// ------------------------------------------------------------------ showing it
function show(v) {
  const out = document.getElementById("verdict");
  out.dataset.verdict = v.kind;
  out.className = "verdict v-" + v.kind;
  out.textContent = VERDICT_TEXT[v.kind];
  const rs = document.getElementById("reasons");
  rs.dataset.reasons = v.reasons.join(",");
  rs.textContent = v.kind === "held" ? "0 < l < L, some g\u2c7c > 0 > some g\u2c7c, and \u03b5 > 0: " +
    "every small move of the fingers keeps the grasp" : v.reasons.map(reasonText).join("; ");
  const ps = document.getElementById("pieces");
  ps.dataset.pieces = v.pieces.join(",");
  const st = D.stable;
  const named = v.pieces.map(p => pieceText(p) + (st && p === st.name ? " (the Stable GFPR)" : ""));
  const SHOWN = 10;
  ps.textContent = named.length === 0 ? "in no piece" : "in " + named.slice(0, SHOWN).join(", ") +
    (named.length > SHOWN ? " and " + (named.length - SHOWN) + " more" : "");
  ps.title = named.join(", ");
  const inside = new Set(v.pieces);
  document.querySelectorAll("tr[data-piece]").forEach(tr =>
    tr.classList.toggle("here", inside.has(tr.dataset.piece)));
  const an = document.getElementById("anchor-check");
  const a = state.anchor === null ? null : ANCHORS.get(state.anchor);
  an.dataset.anchor = a ? a.key : "";
  an.dataset.python = a ? a.verdict : "";
  an.textContent = a ? "at " + a.text + ": the exact pipeline (Python) says " +
    VERDICT_TEXT[a.verdict] + (a.epsilon ? ", \u03b5 = " + a.epsilon.exact + " \u2248 " +
    a.epsilon.approx : "") : "";
  inputs.forEach((inp, i) => {
    if (document.activeElement !== inp || state.anchor) inp.value = state.text[i];
    sliders[i].value = String(E.approx(state.l[i]));
  });
  showBall();
}

function showBall() {
  const st = X.stable, out = document.getElementById("ball");
  if (!st || !out) return;
  let d2 = E.neg(T(st.radius2));
  state.l.forEach((x, i) => { const u = E.sub(x, T(st.centre[i])); d2 = E.add(d2, E.mul(u, u)); });
  const s = E.sign(d2);
  const inCube = state.l.every((x, i) => E.cmp(x, T(st.icr[i][0])) >= 0 && E.cmp(x, T(st.icr[i][1])) <= 0);
  out.dataset.ball = s < 0 ? "inside" : s === 0 ? "sphere" : "outside";
  out.dataset.icr = inCube ? "yes" : "no";
  out.textContent = "|l \u2212 c| " + (s < 0 ? "<" : s === 0 ? "=" : ">") + " r: " +
    (s < 0 ? "inside the stable ball" : s === 0 ? "on the stable ball's sphere" : "outside the stable ball") +
    "; every finger in its ICR interval: " + (inCube ? "yes" : "no");
}

function contact(f, x) { return [f.start[0] + x * f.t[0], f.start[1] + x * f.t[1]]; }

function objectTraces(l) {
  const size = D.size, cx = [], cy = [], px = [], py = [];
  D.fingers.forEach((f, i) => {
    const p = contact(f, l[i]);
    px.push(p[0]); py.push(p[1]);
    cx.push(p[0]); cy.push(p[1]);
    f.cone.forEach(u => { cx.push(p[0] + 0.15 * size * u[0]); cy.push(p[1] + 0.15 * size * u[1]); });
    cx.push(p[0], null); cy.push(p[1], null);
  });
  return {cones: [cx, cy], contacts: [px, py]};
}

// The verdict and the words at once; the pictures after the events of this turn (many changes,
// one redraw).
let frame = null;
// ------------------------------------------------------------------ the mechanics at l
// A balancing internal force alpha_q h_q + alpha_r h_r of the first piece V^s_qr containing l
// (the Stable GFPR first): alpha_q = |g_r|, alpha_r = |g_q| (both 1 when both are 0, a lone
// h_j when only g_j = 0), so alpha_q g_q + alpha_r g_r = 0 exactly.
function balance(v) {
  if (v.kind === "not-held" || v.pieces.length === 0) return null;
  const st = D.stable, names = v.pieces.slice();
  if (st && names.includes(st.name)) names.unshift(st.name);
  const p = X.pieces.find(q => q.name === names[0]);
  const jq = HIDX.get(p.q), jr = HIDX.get(p.r), gq = v.gs[jq], gr = v.gs[jr];
  const sq = v.signs[jq], sr = v.signs[jr], one = E.rational(E.Q(1n));
  let aq, ar;
  if (sq === 0 && sr === 0) { aq = one; ar = one; }
  else if (sq === 0) { aq = one; ar = new Map(); }
  else if (sr === 0) { aq = new Map(); ar = one; }
  else { aq = sr < 0 ? E.neg(gr) : gr; ar = sq < 0 ? E.neg(gq) : gq; }
  const zero = E.add(E.mul(aq, gq), E.mul(ar, gr)).size === 0;
  return {piece: p.name, q: p.q, r: p.r, jq, jr, aq, ar, zero};
}

function forces(b, l) {  // the finger forces f_i = sum over finger i's cone edges of k_c ê_c
  const M = D.mechanics, aq = E.approx(b.aq), ar = E.approx(b.ar);
  const k = M.rays[b.jq].map((x, c) => aq * x + ar * M.rays[b.jr][c]);
  const f = D.fingers.map(() => [0, 0]);
  M.columns.forEach((col, c) => { f[col.finger][0] += k[c] * col.v[0]; f[col.finger][1] += k[c] * col.v[1]; });
  return f;
}

function forceTraces(b, l) {
  const ax = [], ay = [], sz = [], lx = [], ly = [];
  if (b) {
    const f = forces(b, l), big = Math.max(...f.map(v => Math.hypot(v[0], v[1]))) || 1;
    D.fingers.forEach((fi, i) => {
      const p = contact(fi, l[i]), s = 0.22 * D.size / big, m = Math.hypot(f[i][0], f[i][1]);
      if (m === 0) return;
      ax.push(p[0], p[0] + s * f[i][0], null); ay.push(p[1], p[1] + s * f[i][1], null);
      sz.push(0, 11, 0);
      const u = [f[i][0] / m, f[i][1] / m], R = 2 * D.size;
      lx.push(p[0] - R * u[0], p[0] + R * u[0], null); ly.push(p[1] - R * u[1], p[1] + R * u[1], null);
    });
  }
  return {arrows: [ax, ay, sz], action: [lx, ly]};
}

// the weights' proportions, for reading (the exact weights make the moment exactly 0)
function ratio(b) {
  const q = E.approx(b.aq), r = E.approx(b.ar), t = q + r;
  return fmt(q / t, b.aq) + " : " + fmt(r / t, b.ar);
}

function showBalance(b) {
  const out = document.getElementById("balance");
  if (!b) {
    out.textContent = "No internal force in the friction cones balances the object here.";
    return;
  }
  out.textContent = "Balancing internal force (in " + pieceText(b.piece) + "): α" + SUB(b.q) +
    "h" + SUB(b.q) + " + α" + SUB(b.r) + "h" + SUB(b.r) + ", α" + SUB(b.q) + " : α" + SUB(b.r) + " ≈ " + ratio(b) +
    (b.zero ? " (its moment α" + SUB(b.q) + "g" + SUB(b.q) + " + α" + SUB(b.r) + "g" +
     SUB(b.r) + " = 0 exactly)" : "");
}

// The bars of g_j(l) in unit form (the signed distance from l to P_j), 0 marked; signs exact.
function showBars(v) {
  const svg = document.getElementById("g-bars");
  if (!v.gs.length) { svg.innerHTML = ""; return; }
  svg.dataset.signs = v.signs.join(",");
  const l = state.l.map(E.approx);
  const gu = D.hyperplanes.map(h => h.offset + h.normal.reduce((a, c, i) => a + c * l[i], 0));
  const W = 280, Hh = 90, mid = 45, w = W / gu.length, big = Math.max(...gu.map(Math.abs)) || 1;
  const parts = [];  // the SVG's children as markup (set as innerHTML: SVG's namespace)
  const el = (tag, at, txt) => parts.push("<" + tag + Object.entries(at).map(([k, x]) =>
    " " + k + '="' + x + '"').join("") + (txt === undefined ? "/>" : ">" + txt + "</" + tag + ">"));
  gu.forEach((x, j) => {
    const s = v.signs[j], h = s === 0 ? 0 : Math.max(2, 32 * Math.abs(x) / big);
    const colour = s > 0 ? "#5e3c99" : s < 0 ? "#e66101" : "#111";
    if (s === 0) el("rect", {x: j * w + 3, y: mid - 2, width: w - 6, height: 4, fill: colour});
    else el("rect", {x: j * w + 3, y: s > 0 ? mid - h : mid, width: w - 6, height: h, fill: colour});
    el("text", {x: j * w + w / 2, y: Hh - 2, "text-anchor": "middle", "font-size": 11},
       "P" + SUB(H[j].label) + (s === 0 ? " 0" : ""));
  });
  el("line", {x1: 0, x2: W, y1: mid, y2: mid, stroke: "#000", "stroke-width": 1});
  el("text", {x: 2, y: 10, "font-size": 10, fill: "#555"}, "gⱼ(l) > 0 (Pⱼ⁺)");
  el("text", {x: W - 2, y: mid - 3, "font-size": 10, fill: "#555", "text-anchor": "end"}, "0");
  svg.innerHTML = parts.join("");
}

// epsilon at l in floating point (the same brute force as epsilon.float_epsilon): a reading only
function floatEpsilon(l) {
  const M = D.mechanics, P = M.columns.map(col => {
    const f = D.fingers[col.finger], r = contact(f, l[col.finger]);
    const u = col.unit, a = [r[0] - M.centroid[0], r[1] - M.centroid[1]];
    return [u[0], u[1], (a[0] * u[1] - a[1] * u[0]) / M.rho];
  });
  let best = Infinity, any = false;
  const m = P.length;
  for (let i = 0; i < m; i++) for (let j = i + 1; j < m; j++) for (let k = j + 1; k < m; k++) {
    const a = P[i], u = P[j].map((x, t) => x - a[t]), w = P[k].map((x, t) => x - a[t]);
    let nv = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const nn = Math.hypot(...nv);
    if (nn === 0) continue;
    nv = nv.map(x => x / nn);
    const h = nv[0] * a[0] + nv[1] * a[1] + nv[2] * a[2];
    let pos = false, neg = false;
    P.forEach(p => { const d = nv[0] * p[0] + nv[1] * p[1] + nv[2] * p[2] - h;
                     pos = pos || d > 1e-12; neg = neg || d < -1e-12; });
    if (pos && neg) continue;
    any = true;
    best = Math.min(best, pos ? -h : h);
  }
  return !any || best <= 0 ? 0 : best;
}

function showEpsilon(v) {
  const out = document.getElementById("epsilon");
  const e = v.kind === "held" || (v.kind === "boundary" && !v.reasons.includes("epsilon:0"))
    ? floatEpsilon(state.l.map(E.approx)) : 0;
  out.textContent = v.kind === "not-held" || v.reasons.includes("epsilon:0") ? "ε = 0 here (exact)"
    : "ε ≈ " + e.toFixed(4) + " here (float; the exact ε is given at the exact points)";
}

// the elements whose words change with l: their terms glossed after every change
const DYNAMIC = ["verdict", "reasons", "pieces", "ball", "anchor-check", "balance", "epsilon"];
function update() {
  const v = exactVerdict(state.l);
  show(v);
  state.verdict = v;
  showBalance(balance(v));
  showBars(v);
  showEpsilon(v);
  DYNAMIC.forEach(id => Gloss.apply(document.getElementById(id)));
  if (frame === null) frame = setTimeout(() => { frame = null; redraw(); }, 0);
  document.body.dataset.updates = String(Number(document.body.dataset.updates || "0") + 1);
  return v;
}

function redraw() {
  const l = state.l.map(E.approx);
  document.body.dataset.drawn = document.body.dataset.updates;
  const o = objectTraces(l), t = D.traces.object;
  const fo = forceTraces(state.verdict ? balance(state.verdict) : null, l);
  Plotly.restyle("object-view", {x: [o.cones[0], o.contacts[0], fo.arrows[0], fo.action[0]],
                                 y: [o.cones[1], o.contacts[1], fo.arrows[1], fo.action[1]]},
                 [t.cones, t.contacts, t.forces, t.action]);
  Plotly.restyle("object-view", {"marker.size": [fo.arrows[2]]}, [t.forces]);
  if (D.traces.region) {
    const upd = {x: [[l[0]]], y: [[l[1]]]};
    if (n === 3) upd.z = [[l[2]]];
    Plotly.restyle("region-view", upd, [D.traces.region.point]);
    if (n === 3) {  // three lines through l across the box: l stays visible inside the ball
      const L = D.fingers.map(f => f.length), cx = [], cy = [], cz = [];
      [0, 1, 2].forEach(k => {
        const a = l.slice(), b = l.slice();
        a[k] = 0; b[k] = L[k];
        cx.push(a[0], b[0], null); cy.push(a[1], b[1], null); cz.push(a[2], b[2], null);
      });
      Plotly.restyle("region-view", {x: [cx], y: [cy], z: [cz]}, [D.traces.region.cross]);
    }
  }
  D.traces.sections.forEach((s, k) => updateSection("section-" + k, s, l));
  if (D.traces.slices.length) updateSection("slice-view", D.traces.slices[state.fixed], l);
}

// A section through l, drawn on a grid by the float copy of the GFPR test (a picture only).
function floatHeld(m) {
  const gs = D.hyperplanes.map(h => h.offset + h.normal.reduce((a, c, i) => a + c * m[i], 0));
  return Math.min(...gs) <= 0 && 0 <= Math.max(...gs);
}
function updateSection(id, s, l) {
  const [i, j] = s.pair, z = [], N = D.grid;
  for (let b = 0; b < N; b++) {
    const row = [];
    for (let a = 0; a < N; a++) {
      const m = l.slice();
      m[i] = D.fingers[i].length * a / (N - 1);
      m[j] = D.fingers[j].length * b / (N - 1);
      row.push(floatHeld(m) ? 1 : 0);
    }
    z.push(row);
  }
  Plotly.restyle(id, {z: [z]}, [s.grid]);
  Plotly.restyle(id, {x: [[l[i]]], y: [[l[j]]]}, [s.point]);
  const others = l.map((x, k) => k).filter(k => k !== i && k !== j);
  const Li = D.fingers[i].length, Lj = D.fingers[j].length;
  // each P_j: a x + b y + c = 0 in (l_i, l_j), the other fingers where they are; clipped to the box
  const px = [], py = [], pt = [];
  D.hyperplanes.forEach((h, k) => {
    const a = h.normal[i], b = h.normal[j];
    const c0 = h.offset + others.reduce((acc, m) => acc + h.normal[m] * l[m], 0);
    const pts = [];
    if (Math.abs(b) > 1e-12) [0, Li].forEach(x => { const y = -(c0 + a * x) / b; if (y >= 0 && y <= Lj) pts.push([x, y]); });
    if (Math.abs(a) > 1e-12) [0, Lj].forEach(y => { const x = -(c0 + b * y) / a; if (x >= 0 && x <= Li) pts.push([x, y]); });
    const seg = pts.length >= 2 ? [pts[0], pts[pts.length - 1]] : [];
    px.push(seg.map(p => p[0])); py.push(seg.map(p => p[1]));
    pt.push(seg.length ? ["P" + SUB(H[k].label), ""] : []);
  });
  Plotly.restyle(id, {x: px, y: py, text: pt}, s.planes);
  const st = D.stable, bx = [], by = [], cx = [], cy = [];
  if (st) {
    const rest = others.reduce((acc, m) => acc + (l[m] - st.centre[m]) ** 2, 0);
    const rr = st.radius ** 2 - rest;
    if (rr > 0) for (let t = 0; t <= 64; t++) {
      bx.push(st.centre[i] + Math.sqrt(rr) * Math.cos(2 * Math.PI * t / 64));
      by.push(st.centre[j] + Math.sqrt(rr) * Math.sin(2 * Math.PI * t / 64));
    }
    const iv = D.icr.intervals;
    if (others.every(m => l[m] >= iv[m][0] && l[m] <= iv[m][1])) {
      cx.push(iv[i][0], iv[i][1], iv[i][1], iv[i][0], iv[i][0]);
      cy.push(iv[j][0], iv[j][0], iv[j][1], iv[j][1], iv[j][0]);
    }
  }
  Plotly.restyle(id, {x: [bx, cx], y: [by, cy]}, [s.ball, s.icr]);
}

// ------------------------------------------------------------------ linked both ways
// A pointer position becomes a multiple of 1/1000 on the finger's edge, as the slider's steps.
function setFromPointer(i, x) {
  const max = Number(sliders[i].max);
  const k = Math.round(Math.min(Math.max(x, 0), max) * 1000);
  const t = (k / 1000).toFixed(3).replace(/\.?0+$/, "");
  inputs[i].value = t;
  setFinger(i, E.Q(BigInt(k), 1000n), t);
  errorBox.textContent = "";
}

function dataPoint(gd, ev) {  // the pointer in the plot's data coordinates
  const xa = gd._fullLayout.xaxis, ya = gd._fullLayout.yaxis, bb = gd.getBoundingClientRect();
  return [xa.p2l(ev.clientX - bb.left - xa._offset), ya.p2l(ev.clientY - bb.top - ya._offset),
          xa, ya, bb];
}

// Drag a contact along its edge in the object view.
function linkObject() {
  const gd = document.getElementById("object-view");
  let dragging = -1;
  gd.addEventListener("mousedown", ev => {
    const [, , xa, ya, bb] = dataPoint(gd, ev);
    const l = state.l.map(E.approx);
    D.fingers.forEach((f, i) => {
      const p = contact(f, l[i]);
      const px = xa.l2p(p[0]) + xa._offset + bb.left, py = ya.l2p(p[1]) + ya._offset + bb.top;
      if (Math.hypot(px - ev.clientX, py - ev.clientY) <= 14 && dragging < 0) dragging = i;
    });
    if (dragging >= 0) { ev.stopPropagation(); ev.preventDefault(); }
  }, true);
  window.addEventListener("mousemove", ev => {
    if (dragging < 0) return;
    const [x, y] = dataPoint(gd, ev), f = D.fingers[dragging];
    setFromPointer(dragging, (x - f.start[0]) * f.t[0] + (y - f.start[1]) * f.t[1]);
    update();
  });
  window.addEventListener("mouseup", () => { dragging = -1; });
}

// Click in a 2-D view (the rectangle of two fingers, a section) to move the point there.
function linkPlane(id, pair) {  // pair(): the two fingers of the plane's axes
  const gd = document.getElementById(id);
  gd.addEventListener("click", ev => {
    const [i, j] = pair(), [x, y] = dataPoint(gd, ev);
    if (x < 0 || y < 0 || x > D.fingers[i].length || y > D.fingers[j].length) return;
    setFromPointer(i, x);
    setFromPointer(j, y);
    update();
  });
}

// ------------------------------------------------------------------ the guided story
// A step shows the traces of its groups (their meta) and the panel's elements it lists.
const PANEL = ["balance", "epsilon", "g-bars", "ball"];
function showStep(key) {
  const step = D.story.find(s => s.key === key);
  document.querySelectorAll("button[data-step]").forEach(b =>
    b.setAttribute("aria-pressed", String(b.dataset.step === key)));
  document.querySelectorAll("[data-step-text]").forEach(d => { d.hidden = d.dataset.stepText !== key; });
  PANEL.forEach(id => { const e = document.getElementById(id); if (e) e.hidden = !step.panel.includes(id); });
  const ids = ["object-view", "region-view", "slice-view"].concat(
    D.traces.sections.map((s, k) => "section-" + k));
  ids.forEach(id => {
    const gd = document.getElementById(id);
    if (!gd || !gd.data) return;
    const vis = gd.data.map((t, k) => key === "all" ? ORIGINAL[id][k]
      : step.groups.includes(t.meta) ? (t.meta === "pieces" ? true : ORIGINAL[id][k] === false ? false : true)
      : false);
    Plotly.restyle(gd, {visible: vis});
  });
  document.body.dataset.step = key;
}
const ORIGINAL = {};

const figs = JSON.parse(document.getElementById("exactgrasp-figures").textContent);
Plotly.newPlot("object-view", figs.object.data, figs.object.layout, CONFIG);
if (figs.region) Plotly.newPlot("region-view", figs.region.data, figs.region.layout, CONFIG);
figs.sections.forEach((f, k) => Plotly.newPlot("section-" + k, f.data, f.layout, CONFIG));
state.fixed = 0;
if (figs.slices.length) Plotly.newPlot("slice-view", figs.slices[0].data, figs.slices[0].layout, CONFIG);
// the slice's fixed finger chosen: its figure drawn through l, the story's step kept
function fixFinger(k) {
  state.fixed = k;
  const f = figs.slices[k], gd = document.getElementById("slice-view");
  return Plotly.react(gd, f.data, f.layout, CONFIG).then(() => {
    gd.dataset.fixed = String(k);
    redraw();
    if (document.body.dataset.step) showStep(document.body.dataset.step);
  });
}
const fixedSelect = document.getElementById("slice-fixed");
if (fixedSelect) fixedSelect.addEventListener("change", () => fixFinger(Number(fixedSelect.value)));
inputs.forEach((inp, i) => inp.addEventListener("change", () => onTyped(i)));
sliders.forEach((sl, i) => sl.addEventListener("input", () => onSlid(i)));
document.querySelectorAll("button[data-anchor]").forEach(b =>
  b.addEventListener("click", () => snap(b.dataset.anchor)));
const select = document.getElementById("anchor-select");
select.addEventListener("change", () => { if (select.value) snap(select.value); });
[["object-view", figs.object], ["region-view", figs.region],
 ["slice-view", figs.slices[0]]].concat(
  figs.sections.map((f, k) => ["section-" + k, f])).forEach(([id, f]) => {
  if (f) ORIGINAL[id] = f.data.map(t => (t.visible === undefined ? true : t.visible));
});
document.querySelectorAll("button[data-step]").forEach(b =>
  b.addEventListener("click", () => showStep(b.dataset.step)));
linkObject();
if (n === 2) linkPlane("region-view", () => [0, 1]);
D.traces.sections.forEach((sec, k) => linkPlane("section-" + k, () => sec.pair));
if (D.traces.slices.length) {
  document.getElementById("slice-view").dataset.fixed = "0";
  linkPlane("slice-view", () => D.traces.slices[state.fixed].pair);
}
["header", "controls", "views", "tables"].forEach(id =>
  Gloss.apply(id === "header" ? document.querySelector("header") : document.getElementById(id)));
snap(X.anchors[0].key);
document.body.dataset.ready = "yes";
