// sketchbot page, Tactile tab: upload a recording (.npy or .csv) -> POST /api/tactile/detect -> the onset and the
// plots of Fig. 5.6-5.17 (coefficient, |F[1]| against eps, displacement, velocity) drawn here as SVG (the page's
// Content-Security-Policy allows no data: images). Uses $, el, api, showError, svgPen of app.js.
"use strict";

const TC_POINTS = 1500;  // points per curve at most (every k-th frame of a long recording)

function tcChart(svg, t, series, opts = {}) {
  // series: [{ values, cls, label }]; opts: { threshold, marks (bool per point: red dots), ylabel }
  svg.innerHTML = "";
  const mk = svgPen(svg);
  const W = 480, H = 120, L = 46, R = 8, T = 8, B = 22;
  const all = series.flatMap((s) => s.values).concat(opts.threshold !== undefined ? [opts.threshold] : []);
  let lo = Math.min(...all), hi = Math.max(...all);
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const t0 = t[0], t1 = t[t.length - 1] > t0 ? t[t.length - 1] : t0 + 1;
  const x = (v) => L + ((v - t0) / (t1 - t0)) * (W - L - R);
  const y = (v) => H - B - ((v - lo) / (hi - lo)) * (H - T - B);
  mk("line", { x1: L, y1: H - B, x2: W - R, y2: H - B, class: "axis" });
  mk("line", { x1: L, y1: T, x2: L, y2: H - B, class: "axis" });
  mk("text", { x: L - 4, y: T + 8, class: "tick", "text-anchor": "end" }, hi.toPrecision(3));
  mk("text", { x: L - 4, y: H - B, class: "tick", "text-anchor": "end" }, lo.toPrecision(3));
  mk("text", { x: L, y: H - 6, class: "tick" }, `${t0.toFixed(2)} s`);
  mk("text", { x: W - R, y: H - 6, class: "tick", "text-anchor": "end" }, `${t1.toFixed(2)} s`);
  mk("text", { x: L + 6, y: T + 10, class: "tick" }, opts.ylabel || "");
  if (opts.threshold !== undefined) {
    mk("line", { x1: L, y1: y(opts.threshold), x2: W - R, y2: y(opts.threshold), class: "tc-eps" });
  }
  for (const s of series) {
    const d = s.values.map((v, i) => `${x(t[i]).toFixed(1)},${y(v).toFixed(1)}`).join(" ");
    mk("polyline", { points: d, class: `tc-line ${s.cls}` });
  }
  if (opts.marks) {
    opts.marks.forEach((on, i) => {
      if (on) mk("circle", { cx: x(t[i]).toFixed(1), cy: y(series[0].values[i]).toFixed(1), r: 1.6, class: "tc-slip" });
    });
  }
  if (opts.onset !== null && opts.onset !== undefined) {
    mk("line", { x1: x(opts.onset), y1: T, x2: x(opts.onset), y2: H - B, class: "tc-onset" });
  }
}

function tcShow(doc) {
  const k = Math.max(1, Math.ceil(doc.frames / TC_POINTS));
  const pick = (a) => a.filter((_, i) => i % k === 0);
  const t = pick(doc.time_s);
  // a stride keeps a slip mark if any frame it stands for slipped
  const marks = t.map((_, j) => doc.slip.slice(j * k, (j + 1) * k).some(Boolean));
  const d = doc.displacement_mm[doc.frames - 1];
  const onset = doc.onset_s === null ? "no slip detected" : `slip onset at ${doc.onset_s.toFixed(3)} s`;
  $("tc-summary").textContent = `${doc.frames} frames of ${doc.shape.join("×")} at ${doc.rate_hz.toPrecision(4)} Hz `
    + `(${doc.method}): ${onset}; ${doc.slip.filter(Boolean).length} frames flagged; final displacement `
    + `[vertical, horizontal] = [${d[0].toFixed(2)}, ${d[1].toFixed(2)}] mm`;
  const col = (rows, c) => pick(rows).map((r) => r[c]);
  tcChart($("tc-coef"), t, [{ values: pick(doc.coefficient), cls: "c0" }], { ylabel: "correlation coefficient r", onset: doc.onset_s });
  tcChart($("tc-f1"), t, [{ values: pick(doc.f1), cls: "c2" }],
    { ylabel: `|F[1]| (threshold ${doc.threshold})`, threshold: doc.threshold, marks, onset: doc.onset_s });
  tcChart($("tc-disp"), t, [{ values: col(doc.displacement_mm, 0), cls: "c0" }, { values: col(doc.displacement_mm, 1), cls: "c1" }],
    { ylabel: "displacement (mm): vertical, horizontal", onset: doc.onset_s });
  tcChart($("tc-vel"), t, [{ values: col(doc.velocity_mm_s, 0), cls: "c0" }, { values: col(doc.velocity_mm_s, 1), cls: "c1" }],
    { ylabel: "velocity (mm/s): vertical, horizontal", onset: doc.onset_s });
  $("tc-result").hidden = false;
}

async function tcDetect(event) {
  event.preventDefault();
  showError($("tc-error"), null);
  const file = $("tc-file").files[0];
  if (!file) { showError($("tc-error"), { detail: "Choose a recording: .npy (T, M, N) or .csv (time, M·N values per row)." }); return; }
  const q = new URLSearchParams({ k: $("tc-k").value, eps: $("tc-eps").value, taxel_mm: $("tc-taxel").value,
                                  method: $("tc-method").value, shape: $("tc-shape").value });
  if ($("tc-rate").value) q.set("rate", $("tc-rate").value);
  const form = new FormData();
  form.append("file", file, file.name);
  $("tc-run").disabled = true;
  $("tc-summary").textContent = "detecting…";
  try {
    // headers: {} so the browser writes the multipart Content-Type (api() defaults to JSON)
    const { body } = await api(`/api/tactile/detect?${q}`, { method: "POST", body: form, headers: {} });
    tcShow(body);
  } catch (problem) {
    $("tc-summary").textContent = "";
    showError($("tc-error"), problem);
  } finally {
    $("tc-run").disabled = false;
  }
}

$("tc-form").addEventListener("submit", tcDetect);
if (location.hash === "#tactile") { $("tab-view-tactile").click(); }
