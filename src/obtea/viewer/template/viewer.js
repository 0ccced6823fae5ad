// obtea viewer: the tree (folded, lazily rendered), search, and a tick-by-tick replay.
// Everything the page shows comes from the JSON block #obtea-data; nothing is fetched.
(function () {
  "use strict";
  const D = JSON.parse(document.getElementById("obtea-data").textContent);
  const n = D.kind.length;
  const T = D.ticks.length;
  const STATUS = { 1: "running", 2: "success", 3: "failure" };
  const SYMBOL = { fallback: "?", sequence: "\u2192", inverter: "!", decorator: "\u25C6", subtree: "\u25A3",
                   condition: "\u25EF", action: "\u25B6" };
  const $ = (id) => document.getElementById(id);

  // --- the tree: children lists, fold state, rendered elements --------------------------------
  const kids = Array.from({ length: n }, () => []);
  const depth = new Uint32Array(n);
  for (let i = 1; i < n; i++) { kids[D.parent[i]].push(i); depth[i] = depth[D.parent[i]] + 1; }
  const folded = new Uint8Array(n);
  for (const i of D.fold) if (kids[i].length) folded[i] = 1;
  const li = new Array(n);          // rendered <li> of each node (undefined: not rendered yet)
  const filled = new Uint8Array(n); // children rendered into the node's <ul>
  const cur = new Uint8Array(n);    // status of each node in the shown tick (0: not ticked)
  const isMatch = new Uint8Array(n);
  const timings = {};

  const ESC = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" };
  const esc = (text) => String(text).replace(/[&<>"]/g, (c) => ESC[c]);
  const rowClassName = (i) => "row" + (cur[i] ? " st-" + cur[i] : "") + (isMatch[i] ? " match" : "") +
    (i === currentMatch() ? " current" : "");

  // The HTML of node i and of every descendant its unfolded ancestors show, built as one string
  // (one parse is much faster than creating thousands of elements one by one); iterative, so
  // deep trees are fine.
  function subtreeHtml(start) {
    const out = [];
    const stack = [start];
    while (stack.length) {
      const i = stack.pop();
      if (i < 0) { out.push("</ul></li>"); continue; }
      const many = kids[i].length;
      out.push('<li data-i="', i, '"', many && folded[i] ? ' class="folded"' : "", '><div class="', rowClassName(i),
        '"><span class="tog">', many ? (folded[i] ? "\u25B8" : "\u25BE") : "", '</span><span class="k">',
        SYMBOL[D.kind[i]] || "\u00B7", '</span><span class="l">', esc(D.label[i]), "</span>");
      if (D.hint[i]) out.push('<span class="h">', esc(D.hint[i]), "</span>");
      if (many && folded[i]) out.push('<span class="n">(', many, ")</span>");
      out.push("</div>");
      if (!many) { out.push("</li>"); continue; }
      out.push("<ul>");
      if (folded[i]) { out.push("</ul></li>"); continue; }
      filled[i] = 1;
      stack.push(-1);
      for (let j = many - 1; j >= 0; j--) stack.push(kids[i][j]);
    }
    return out.join("");
  }

  function index(container) {
    for (const item of container.querySelectorAll("li")) li[+item.dataset.i] = item;
  }

  // Render the whole tree again as the fold state says.
  function rebuild() {
    li.fill(undefined);
    filled.fill(0);
    const tree = $("tree");
    tree.innerHTML = n ? subtreeHtml(0) : "";
    index(tree);
  }

  // Render the children of node i (rendered, just unfolded) into its list.
  function fill(i) {
    if (filled[i] || folded[i] || !li[i]) return;
    filled[i] = 1;
    const list = li[i].lastChild;
    list.innerHTML = kids[i].map(subtreeHtml).join("");
    index(list);
  }

  function setFolded(i, value) {
    if (!kids[i].length || folded[i] === value) return;
    folded[i] = value;
    if (!li[i]) return;
    setFoldedClass(i);
    if (!value) fill(i);
  }

  // Unfold every ancestor of i, so that i is rendered.
  function reveal(i) {
    const chain = [];
    for (let p = D.parent[i]; p >= 0; p = D.parent[p]) chain.push(p);
    for (let j = chain.length - 1; j >= 0; j--) setFolded(chain[j], 0);
  }

  function expandAll() {
    const t0 = performance.now();
    folded.fill(0);
    rebuild();
    timings.expandAll = performance.now() - t0;
    return timings.expandAll;
  }

  function collapseAll() {
    const t0 = performance.now();
    for (let i = 1; i < n; i++) if (kids[i].length) folded[i] = 1;
    rebuild();
    timings.collapseAll = performance.now() - t0;
    return timings.collapseAll;
  }

  function setFoldedClass(i) {
    li[i].className = folded[i] ? "folded" : "";
    const r = li[i].firstChild;
    r.firstChild.textContent = folded[i] ? "\u25B8" : "\u25BE";
    const more = r.querySelector(".n");
    if (folded[i] && !more) {
      const m = document.createElement("span");
      m.className = "n";
      m.textContent = "(" + kids[i].length + ")";
      r.append(m);
    } else if (!folded[i] && more) more.remove();
  }

  function rowClass(i) {
    if (li[i]) li[i].firstChild.className = rowClassName(i);
  }

  // --- replay ------------------------------------------------------------------------------
  let shown = 0;
  let stateCache = { k: 0, atoms: new Set(D.init || []) };

  function stateAt(k) {
    if (k < stateCache.k) stateCache = { k: 0, atoms: new Set(D.init || []) };
    const atoms = new Set(stateCache.atoms);
    for (let t = stateCache.k; t < k; t++) {
      for (const a of D.ticks[t].del) atoms.delete(a);
      for (const a of D.ticks[t].add) atoms.add(a);
    }
    stateCache = { k: k, atoms: atoms };
    return atoms;
  }

  function step(k) {
    k = Math.max(0, Math.min(T, k | 0));
    const before = shown ? D.ticks[shown - 1].s : [];
    for (let j = 0; j < before.length; j += 2) { cur[before[j]] = 0; rowClass(before[j]); }
    shown = k;
    const now = k ? D.ticks[k - 1].s : [];
    let deepest = -1;
    for (let j = 0; j < now.length; j += 2) {
      cur[now[j]] = now[j + 1];
      if (now[j + 1] === 1 && (deepest < 0 || depth[now[j]] > depth[deepest])) deepest = now[j];
    }
    if ($("follow").checked && deepest >= 0) reveal(deepest);
    for (let j = 0; j < now.length; j += 2) rowClass(now[j]);
    if ($("follow").checked && deepest >= 0 && li[deepest]) li[deepest].firstChild.scrollIntoView({ block: "nearest" });
    showSide(k);
    return k;
  }

  function showSide(k) {
    $("slider").value = k;
    $("tick-label").textContent = "tick " + k + " / " + T;
    $("side-tick").textContent = k ? k + " of " + T : "0 (before the first tick)";
    const tick = k ? D.ticks[k - 1] : null;
    const status = $("root-status");
    status.textContent = tick ? STATUS[tick.st] || "idle" : "\u2014";
    status.className = tick ? "st-" + tick.st : "";
    $("action").textContent = tick && tick.act ? tick.act : "\u2014";
    $("action-cost").textContent = tick && tick.ac !== null ? tick.ac : "\u2014";
    $("total-cost").textContent = tick && tick.tc !== null ? tick.tc : (k === 0 && D.init ? 0 : "\u2014");
    const list = $("state");
    list.textContent = "";
    if (!D.init) { $("state-note").textContent = "(not in this log)"; $("state-filter").hidden = true; return; }
    const atoms = stateAt(k);
    const added = new Set(tick ? tick.add : []);
    const removed = tick ? tick.del : [];
    $("state-note").textContent = (k ? "after the tick's action" : "initial") + ", " + atoms.size + " atoms";
    const frag = document.createDocumentFragment();
    const filter = $("state-filter").value.trim().toLowerCase();
    const rest = Array.from(atoms).filter((a) => !added.has(a)).sort();
    const names = Array.from(added).sort().concat(removed.slice().sort(), rest)
      .filter((a) => !filter || a.toLowerCase().includes(filter));
    for (const a of names) {
      const item = document.createElement("li");
      item.textContent = a;
      if (added.has(a)) item.className = "added";
      else if (!atoms.has(a)) item.className = "removed";
      frag.append(item);
    }
    list.append(frag);
  }

  let timer = null;
  function play() {
    if (timer) { clearInterval(timer); timer = null; $("play").textContent = "play"; return; }
    if (shown >= T) step(0);
    $("play").textContent = "pause";
    timer = setInterval(() => { if (shown >= T) play(); else step(shown + 1); }, 500);
  }

  // --- search ------------------------------------------------------------------------------
  let matches = [];
  let at = -1;
  let searched = "";
  function currentMatch() { return at >= 0 ? matches[at] : -1; }

  function search(query) {
    searched = query;
    const old = matches;
    matches = [];
    at = -1;
    for (const i of old) { isMatch[i] = 0; rowClass(i); }
    const q = query.trim().toLowerCase();
    if (q) {
      for (let i = 0; i < n; i++) {
        if (D.label[i].toLowerCase().includes(q)) {
          matches.push(i);
          isMatch[i] = 1;
        }
      }
    }
    for (const i of matches) rowClass(i);
    $("search-count").textContent = q ? matches.length + (matches.length === 1 ? " match" : " matches") : "";
    if (matches.length) nextMatch(1);
    return matches.length;
  }

  function nextMatch(direction) {
    if (!matches.length) return -1;
    const old = currentMatch();
    at = (at + direction + matches.length) % matches.length;
    if (old >= 0) rowClass(old);
    const i = matches[at];
    reveal(i);
    rowClass(i);
    li[i].firstChild.scrollIntoView({ block: "center" });
    $("search-count").textContent = (at + 1) + " of " + matches.length;
    return i;
  }

  // --- page ----------------------------------------------------------------------------------
  function header() {
    document.title = D.title;
    $("title").textContent = D.title;
    const line = (id, name, text) => {
      const el = $(id);
      if (text === null || text === undefined || text === "") { el.remove(); return null; }
      const b = document.createElement("b");
      b.textContent = name;
      el.append(b);
      if (typeof text === "string") el.append(text); else el.append(text);
      return el;
    };
    line("instruction", "instruction", D.instruction);
    line("goal", "goal", D.goal);
    if (D.dnf.length) {
      const frag = document.createDocumentFragment();
      D.dnf.forEach((term, j) => {
        const t = document.createElement("span");
        t.className = "term";
        t.textContent = (j + 1) + ". " + (term.join(" \u2227 ") || "true");
        frag.append(t);
      });
      line("dnf", "DNF", frag);
    } else $("dnf").remove();
  }

  function wire() {
    $("first").onclick = () => step(0);
    $("prev").onclick = () => step(shown - 1);
    $("next").onclick = () => step(shown + 1);
    $("last").onclick = () => step(T);
    $("play").onclick = play;
    $("slider").max = T;
    $("slider").oninput = (e) => step(+e.target.value);
    $("expand-all").onclick = expandAll;
    $("collapse-all").onclick = collapseAll;
    $("state-filter").oninput = () => showSide(shown);
    let pending = null;
    $("search").oninput = (e) => { clearTimeout(pending); pending = setTimeout(() => search(e.target.value), 120); };
    $("search").onkeydown = (e) => {
      if (e.key === "Enter") { e.preventDefault(); clearTimeout(pending);
        if (e.target.value !== searched) search(e.target.value); else nextMatch(e.shiftKey ? -1 : 1); }
    };
    $("tree").onclick = (e) => {
      const tog = e.target.closest(".tog");
      if (!tog) return;
      const i = +tog.parentNode.parentNode.dataset.i;
      setFolded(i, folded[i] ? 0 : 1);
    };
    document.addEventListener("keydown", (e) => {
      if (e.target.tagName === "INPUT" && e.target.type !== "range" && e.target.type !== "checkbox") return;
      if (e.key === "ArrowRight") step(shown + 1);
      else if (e.key === "ArrowLeft") step(shown - 1);
      else if (e.key === "Home") step(0);
      else if (e.key === "End") step(T);
      else if (e.key === " ") { e.preventDefault(); play(); }
      else return;
      e.preventDefault();
    });
  }

  const t0 = performance.now();
  header();
  rebuild();
  wire();
  step(T ? 1 : 0);
  timings.firstRender = performance.now() - t0;

  // For scripts and tests: drive the page and read what it shows.
  window.obteaViewer = {
    ticks: T, nodes: n, timings: timings, step: step, search: search, nextMatch: nextMatch,
    expandAll: expandAll, collapseAll: collapseAll, setFolded: (i, v) => setFolded(i, v ? 1 : 0),
    shown: () => shown, rendered: () => document.querySelectorAll("#tree li").length,
    visible: () => { let c = 0; for (const e of document.querySelectorAll("#tree .row")) if (e.offsetParent) c++; return c; },
  };
})();
