// The conformance report: an overview of every case, a page per case with the images, a flicker
// and a swipe view and a pixel inspector, the trade, stability and error tables, and where the
// numbers came from. Data: data.js (window.PCPHONG_DATA); per case, cases/<model>/<case>/pixels.js
// (window.PCPHONG_PIXELS), loaded on demand. Runs from file:// with nothing fetched from elsewhere.
"use strict";
const D = window.PCPHONG_DATA;
const $ = (id) => document.getElementById(id);
const CLASSES = ["same", "shading", "depth tie", "drawn by Mesa only", "drawn by the CPU only", "unclassified", "empty",
                 "another texel or weight"];
const pct = (v, d) => (v === undefined ? "" : v.toFixed(d));

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") e.className = v; else if (k in e && k !== "loading") e[k] = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

// ---- overview
const COLUMNS = [
  ["#", (c) => c.index, false], ["scene", (c) => c.scene, true], ["camera", (c) => c.camera, true],
  ["model", (c) => c.model, true], ["against", (c) => c.against, true], ["verdict", (c) => c.verdict, true],
  ["status", (c) => c.status || "", true],
  ["identical %", (c) => c.identical_percent, false], ["max LSB", (c) => c.max_error_lsb, false],
  ["% > fail", (c) => c.percent_over_fail, false], ["coverage", (c) => c.coverage_mismatches, false],
  ["shading", (c) => c.differing_pixels && c.differing_pixels.shading, false],
  ["texel", (c) => c.differing_pixels && c.differing_pixels.texel, false],
  ["depth tie", (c) => c.differing_pixels && c.differing_pixels.depth_tie, false],
  ["heat", null, true],
];
// No timing column: a case draws one cold frame a side, which says nothing of speed. Speed is the
// trade's, measured over repeated, warmed-up frames drawn in turn (#trade).
const OVERVIEW_HEADINGS = COLUMNS.map(([name]) => name);
let sortColumn = 0, sortDown = false;

function cell(c, [name, get]) {
  if (name === "heat") {
    return el("td", {class: "text"}, c.error ? "" : el("img", {class: "thumb", loading: "lazy", src: c.dir + "/heat.png", alt: "heat"}));
  }
  let v = get(c);
  if (name === "verdict") return el("td", {class: "verdict " + v}, v);
  if (name === "status") {
    const td = el("td", {class: "verdict " + statusClass(v)}, v);
    if (c.tries) td.title = c.tries.map((t, i) => "try " + (i + 2) + ": " + t.status).join("\n");
    return td;
  }
  if (typeof v === "number") v = name.includes("%") ? pct(v, 3) : String(v);
  const td = el("td", {class: typeof get(c) === "number" ? "" : "text"}, v === undefined ? "" : v);
  if (name === "scene" && c.error) td.title = c.error;
  return td;
}

// A runner status (src/cli/run_status.h) in the verdicts' colours: successes green, warn yellow,
// fail and unexpected-pass red, a renderer that crashed, hung, ran out of memory or erred purple.
function statusClass(s) {
  return s === "warn" ? "warning" : s === "fail" || s === "unexpected-pass" ? "failure"
    : ["crash", "timeout", "resource", "error"].includes(s) ? "error" : s ? "pass" : "";
}

function renderOverview() {
  const head = $("overview").tHead, body = $("overview").tBodies[0];
  head.replaceChildren(el("tr", {}, ...COLUMNS.map(([name], i) => {
    const th = el("th", {class: COLUMNS[i][2] ? "text" : ""}, name + (i === sortColumn ? (sortDown ? " ▼" : " ▲") : ""));
    th.onclick = () => { sortDown = sortColumn === i ? !sortDown : false; sortColumn = i; renderOverview(); };
    return th;
  })));
  const words = $("filter").value.toLowerCase().split(/\s+/).filter(Boolean), verdict = $("verdict-filter").value;
  const get = COLUMNS[sortColumn][1] || ((c) => c.index);
  const rows = D.cases.filter((c) => (!verdict || c.verdict === verdict || c.status === verdict) &&
      words.every((w) => [c.scene, c.camera, c.model, c.against, c.case].join(" ").toLowerCase().includes(w)))
    .sort((a, b) => { const x = get(a), y = get(b); const o = x < y ? -1 : x > y ? 1 : 0; return sortDown ? -o : o; });
  body.replaceChildren(...rows.map((c) => {
    const tr = el("tr", {class: "case-row"}, ...COLUMNS.map((col) => cell(c, col)));
    tr.onclick = () => { location.hash = "case=" + c.index; };
    return tr;
  }));
  $("shown").textContent = rows.length + " of " + D.cases.length + " cases";
}

// ---- one case
let current = null, pixels = null, zoom = 1, flickerTimer = null, showingMesa = false;

function caseByIndex(i) { return D.cases.find((c) => c.index === i); }

function loadPixels(c) {
  const key = c.dir.replace(/^cases\//, "");
  const ready = window.PCPHONG_PIXELS && window.PCPHONG_PIXELS[key];
  const decode = async (entry) => {
    const bin = Uint8Array.from(atob(entry.data), (ch) => ch.charCodeAt(0));
    const stream = new Blob([bin]).stream().pipeThrough(new DecompressionStream("deflate"));
    const planes = new Uint8Array(await new Response(stream).arrayBuffer());
    return {width: entry.width, height: entry.height, planes};
  };
  if (ready) return decode(ready);
  return new Promise((resolve, reject) => {
    const s = el("script", {src: c.dir + "/pixels.js"});
    s.onload = () => decode(window.PCPHONG_PIXELS[key]).then(resolve, reject);
    s.onerror = () => reject(new Error("no inspector data for " + key));
    document.head.append(s);
  });
}

// What the inspector knows of pixel (x, y), rows top-down as in the images.
function pixelInfo(x, y) {
  const p = pixels, n = p.width * p.height, i = y * p.width + x;
  const mesa = Array.from(p.planes.subarray(i * 4, i * 4 + 4)), cpu = Array.from(p.planes.subarray(n * 4 + i * 4, n * 4 + i * 4 + 4));
  const bound = (p.planes[n * 8 + 2 * i] | (p.planes[n * 8 + 2 * i + 1] << 8)) / 100;
  const why = CLASSES[p.planes[n * 10 + i]];
  const err = Math.max(...[0, 1, 2].map((k) => Math.abs(mesa[k] - cpu[k])));
  return {x, y, mesa, cpu, err, bound, why};
}

function showPixel(info) {
  $("inspector").textContent = `(${info.x}, ${info.y})  CPU rgba(${info.cpu.join(", ")})  Mesa rgba(${info.mesa.join(", ")})  ` +
    `error ${info.err} LSB  bound ${info.bound.toFixed(2)} LSB  ${info.why}`;
  $("inspector").dataset.values = JSON.stringify(info);
}

function inspect(ev) {
  if (!pixels) return;
  const x = Math.floor(ev.offsetX / zoom), y = Math.floor(ev.offsetY / zoom);
  if (x >= 0 && y >= 0 && x < pixels.width && y < pixels.height) showPixel(pixelInfo(x, y));
}

function setZoom(z) {
  zoom = z;
  if (!current) return;
  for (const img of document.querySelectorAll("#case-view img.pixel")) img.style.width = current.width * zoom + "px";
}

function setFlicker(mesa) {
  showingMesa = mesa;
  $("img-flicker").src = current.dir + (mesa ? "/mesa.png" : "/cpu.png");
  $("flicker-caption").textContent = "Flicker: " + (mesa ? "Mesa" : "CPU");
  $("flicker-toggle").textContent = mesa ? "Show CPU" : "Show Mesa";
}

function setSwipe(v) { $("img-swipe-cpu").style.clipPath = `inset(0 ${100 - v}% 0 0)`; }

async function openCase(i) {
  const c = caseByIndex(i);
  $("overview-view").hidden = true;
  $("case-view").hidden = false;
  current = c;
  pixels = null;
  $("case-title").textContent = `#${c.index} ${c.case} — ${c.model} against ${c.against}: ${c.verdict.toUpperCase()}`;
  $("case-figures").textContent = c.line || c.error || "";
  if (c.error) return;
  current.width = c.width;
  for (const [id, file] of [["img-cpu", "cpu"], ["img-mesa", "mesa"], ["img-heat", "heat"], ["img-coverage", "coverage"],
                            ["img-swipe-mesa", "mesa"], ["img-swipe-cpu", "cpu"]]) $(id).src = c.dir + "/" + file + ".png";
  setFlicker(false);
  setZoom(Number($("zoom").value));
  setSwipe(Number($("swipe").value));
  $("inspector").textContent = "Loading the pixel data …";
  try {
    pixels = await loadPixels(c);
    $("inspector").textContent = "Point at a pixel.";
  } catch (e) {
    $("inspector").textContent = String(e);
  }
}

function route() {
  const m = location.hash.match(/case=(\d+)/);
  if (m) return openCase(Number(m[1]));
  clearInterval(flickerTimer);
  $("flicker-auto").checked = false;
  $("case-view").hidden = true;
  $("overview-view").hidden = false;
  if (["#trade", "#stability", "#errors", "#provenance"].includes(location.hash)) $(location.hash.slice(1)).scrollIntoView();
}

// ---- tables from Markdown (the same files the CLI writes)
function markdown(md) {
  const out = el("div");
  let table = null;
  for (const line of (md || "").split("\n")) {
    if (line.startsWith("|")) {
      const cells = line.slice(1, line.endsWith("|") ? -1 : undefined).split("|").map((s) => s.trim());
      if (cells.every((s) => /^-+$/.test(s))) continue;
      if (!table) { table = el("table"); out.append(table); table.append(el("tr", {}, ...cells.map((s) => el("th", {class: "text"}, s)))); continue; }
      table.append(el("tr", {}, ...cells.map((s) => el("td", {class: /^[-0-9.]/.test(s) ? "" : "text"}, s))));
    } else {
      table = null;
      if (line.startsWith("### ")) out.append(el("h3", {}, line.slice(4)));
      else if (line.trim()) out.append(el("p", {}, line));
    }
  }
  return out;
}

function job(id, j, extra) {
  const body = $(id);
  if (!j) { body.append(el("p", {}, "Not run (skipped, or run by another shard).")); return; }
  body.append(el("p", {class: j.status}, "Status: " + j.status));
  if (extra) body.append(extra);
  body.append(markdown(j.md));
}

// ---- the trade plot: per scene, frame time (log) against the share of pixels more than 1 LSB from
// Mesa (log, with a floor); one colour per model, named in the legend and on hover (no labels
// on the plot, so none can overlap); the Pareto front as a line; Mesa as a vertical line.
const PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                 "#ff7f0e", "#393b79", "#637939", "#8c6d31", "#843c39"];
const SVG = "http://www.w3.org/2000/svg";
function svg(tag, attrs, ...children) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  for (const c of children) e.append(c);
  return e;
}

function tradePlots(rows) {
  const box = el("div", {class: "trade-plots"});
  const models = [...new Set(rows.filter((r) => r.model !== "mesa").map((r) => r.model + (r.edges === "model" ? " (edges too)" : "")))];
  const colour = (m) => PALETTE[models.indexOf(m) % PALETTE.length];
  const legend = el("p", {class: "legend"});
  for (const m of models) legend.append(el("span", {class: "key", style: `color: ${colour(m)}`}, "● "), m + "   ");
  legend.append("┆ Mesa llvmpipe (dashed)   — Pareto front (ringed points)");
  box.append(legend);
  for (const scene of [...new Set(rows.map((r) => r.scene))]) {
    const rs = rows.filter((r) => r.scene === scene);
    const W = 420, H = 260, L = 56, R = 12, T = 22, B = 40, floor = 1e-3;
    const xs = rs.map((r) => r.median_ms), lx0 = Math.log10(Math.min(...xs)) - 0.05, lx1 = Math.log10(Math.max(...xs)) + 0.05;
    const X = (ms) => L + (Math.log10(ms) - lx0) / (lx1 - lx0 || 1) * (W - L - R);
    const Y = (p) => T + (1 - (Math.log10(Math.max(p, floor)) - Math.log10(floor)) / (2 - Math.log10(floor))) * (H - T - B);
    const plot = svg("svg", {width: W, height: H, class: "trade-plot"});
    plot.append(svg("text", {x: L, y: 14, "font-weight": "bold"}, scene));
    plot.append(svg("rect", {x: L, y: T, width: W - L - R, height: H - T - B, fill: "none", stroke: "#999"}));
    for (const p of [floor, 0.01, 0.1, 1, 10, 100])
      plot.append(svg("text", {x: L - 4, y: Y(p) + 4, "text-anchor": "end", "font-size": 10}, (p === floor ? "≤" : "") + p + "%"));
    plot.append(svg("text", {x: (L + W - R) / 2, y: H - 6, "text-anchor": "middle", "font-size": 11},
                    "median ms per frame (log); y: % of pixels > 1 LSB from Mesa"));
    for (const ms of [Math.min(...xs), Math.max(...xs)])
      plot.append(svg("text", {x: X(ms), y: H - B + 14, "text-anchor": "middle", "font-size": 10}, ms.toFixed(1)));
    const mesa = rs.find((r) => r.model === "mesa");
    if (mesa) plot.append(svg("line", {x1: X(mesa.median_ms), x2: X(mesa.median_ms), y1: T, y2: H - B, stroke: "#000",
                                        "stroke-dasharray": "4 3", "stroke-width": 1.5},
                              svg("title", {}, `Mesa llvmpipe: ${mesa.median_ms.toFixed(2)} ms`)));
    const front = rs.filter((r) => r.pareto).sort((a, b) => a.median_ms - b.median_ms);
    if (front.length > 1)
      plot.append(svg("polyline", {points: front.map((r) => `${X(r.median_ms)},${Y(r.percent_over_1lsb)}`).join(" "),
                                   fill: "none", stroke: "#444", "stroke-width": 1}));
    for (const r of rs.filter((r) => r.model !== "mesa")) {
      const m = r.model + (r.edges === "model" ? " (edges too)" : "");
      plot.append(svg("circle", {cx: X(r.median_ms), cy: Y(r.percent_over_1lsb), r: r.pareto ? 5 : 4, fill: colour(m),
                                 stroke: r.pareto ? "#000" : "none", class: "point"},
                      svg("title", {}, `${m}: ${r.median_ms.toFixed(2)} ms, ${r.percent_over_1lsb.toFixed(3)} % > 1 LSB, ` +
                                       `max ${r.max_lsb} LSB${r.pareto ? ", on the Pareto front" : ""}`)));
    }
    box.append(plot);
  }
  return box;
}

function provenance() {
  const dl = $("provenance-body");
  for (const [k, v] of Object.entries(D.provenance)) dl.append(el("dt", {}, k), el("dd", {}, String(v)));
}

// ---- self-test (#selftest): what the browser test checks, written into #selftest-result
function decoded(src) {
  const img = new Image();
  img.src = src;
  return img.decode().then(() => { if (!img.naturalWidth) throw new Error("empty"); });
}

async function selftest() {
  const problems = [];
  const out = $("selftest-result");
  const step = (what) => { out.hidden = false; out.textContent = "SELFTEST RUNNING " + what; };
  step("thumbnails");
  // Every image of the report decodes: each thumbnail's file is loaded afresh (the page's own
  // thumbnails load lazily, as they scroll into view).
  const thumbs = [...document.querySelectorAll("img.thumb")];
  await Promise.all(thumbs.map((img) => decoded(img.src).catch(() => problems.push("image did not decode: " + img.src))));
  const rows = document.querySelectorAll("#overview tbody tr.case-row").length;
  if (rows !== D.cases.length) problems.push(`overview has ${rows} rows for ${D.cases.length} cases`);
  // The overview's columns are the ones named above, and none of them is a timing.
  const headings = [...document.querySelectorAll("#overview thead th")].map((th) => th.textContent.replace(/ [▲▼]$/, ""));
  if (JSON.stringify(headings) !== JSON.stringify(OVERVIEW_HEADINGS)) problems.push("overview columns: " + headings.join(", "));
  if (headings.some((h) => /\bms\b|time/i.test(h))) problems.push("the overview shows a timing: " + headings.join(", "));
  // Every section shows its content when its job ran, and says "Not run" only when it did not.
  for (const [key, id] of [["trade", "trade-body"], ["stability", "stability-body"], ["error table", "errors-body"]]) {
    const text = $(id).textContent, ran = Boolean(D.jobs[key]);
    if (ran && (text.includes("Not run") || !$(id).querySelector("table"))) problems.push(`section ${id}: job '${key}' ran but shows no table`);
    if (!ran && !text.includes("Not run")) problems.push(`section ${id}: job '${key}' did not run but the section does not say so`);
  }
  if (!$("provenance-body").querySelector("dd")) problems.push("provenance is empty");
  if (!rows) problems.push("the overview is empty");
  const t = D.selftest;
  if (t) {
    step("open case");
    await openCase(t.index);
    step("flicker");
    const before = $("img-flicker").src;
    $("flicker-toggle").click();
    if ($("img-flicker").src === before || !$("img-flicker").src.endsWith("/mesa.png")) problems.push("flicker did not swap the image");
    for (const img of document.querySelectorAll("#case-view img.pixel"))
      await decoded(img.src).catch(() => problems.push("image did not decode: " + img.src));
    step("inspector");
    if (!pixels) problems.push("no pixel data");
    else {
      showPixel(pixelInfo(t.x, t.y));
      const got = JSON.parse($("inspector").dataset.values);
      // The expected values come from the comparison's own record of its worst pixel.
      for (const k of ["mesa", "cpu", "err"])
        if (JSON.stringify(got[k]) !== JSON.stringify(t[k])) problems.push(`inspector ${k} at (${t.x}, ${t.y}): ${JSON.stringify(got[k])}, expected ${JSON.stringify(t[k])}`);
      if (got.err > 0 && !["shading", "depth tie", "another texel or weight"].includes(got.why)) problems.push(`inspector says '${got.why}' of a differing pixel`);
    }
  }
  out.hidden = false;
  out.textContent = problems.length ? "SELFTEST FAIL\n" + problems.join("\n") : `SELFTEST PASS ${rows} rows, ${thumbs.length} images`;
  return out.textContent;
}

function main() {
  $("verdict").textContent = D.verdict_line;
  $("verdict").className = D.verdict;
  $("filter").oninput = renderOverview;
  $("verdict-filter").onchange = renderOverview;
  $("zoom").onchange = () => setZoom(Number($("zoom").value));
  $("flicker-toggle").onclick = () => setFlicker(!showingMesa);
  $("flicker-auto").onchange = (e) => {
    clearInterval(flickerTimer);
    if (e.target.checked) flickerTimer = setInterval(() => setFlicker(!showingMesa), 500);
  };
  $("swipe").oninput = (e) => setSwipe(Number(e.target.value));
  for (const id of ["img-cpu", "img-mesa", "img-heat", "img-coverage", "img-flicker", "img-swipe-cpu"]) $(id).onmousemove = inspect;
  renderOverview();
  job("trade-body", D.jobs.trade, D.jobs.trade && D.jobs.trade.rows ? tradePlots(D.jobs.trade.rows) : null);
  job("stability-body", D.jobs.stability);
  job("errors-body", D.jobs["error table"]);
  provenance();
  window.onhashchange = route;
  // The browser test (tests/report_browser_test.py) awaits window.pcphongSelftest.
  if (location.hash === "#selftest") window.pcphongSelftest = selftest(); else route();
}
main();
