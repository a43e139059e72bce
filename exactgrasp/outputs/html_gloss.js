// Glossary tooltips (html_story.GLOSSARY, in D.glossary): every technical term in the page's
// visible text becomes an <abbr title=...>, plain text by the terms' patterns and the notation
// written with <sub>/<sup> (h<sub>j</sub>, V<sup>1</sup><sub>qr</sub>) by the letter before it.
"use strict";
const Gloss = (() => {
  const G = JSON.parse(document.getElementById("exactgrasp-data").textContent).glossary;
  const RE = new RegExp(G.map(t => "(" + t.forms + ")").join("|"), "g");
  const INDEX = new Map(G.map((t, k) => [t.term, k]));
  const LETTER = {h: "h_j", g: "g_j", P: "P_j", l: "arc length", "\u03b1": "alpha weights", V: "piece"};
  // not glossed: code, the plots (plotly draws SVG text), the bars, a select's options
  const SKIP = new Set(["SCRIPT", "STYLE", "svg", "SELECT", "OPTION", "ABBR", "TEXTAREA"]);
  const rejected = e => SKIP.has(e.nodeName) || e.classList.contains("js-plotly-plot");

  function abbr(k) {
    const a = document.createElement("abbr");
    a.dataset.term = G[k].term;
    a.title = G[k].text;
    return a;
  }
  function textNodes(root) {
    const out = [], w = document.createTreeWalker(root, NodeFilter.SHOW_ELEMENT | NodeFilter.SHOW_TEXT, {
      acceptNode: n => n.nodeType === 3 ? NodeFilter.FILTER_ACCEPT
        : rejected(n) ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_SKIP});
    while (w.nextNode()) out.push(w.currentNode);
    return out;
  }
  function glossText(node) {
    const s = node.nodeValue, parts = [];
    let m, last = 0;
    RE.lastIndex = 0;
    while ((m = RE.exec(s)) !== null) {
      if (m[0] === "") { RE.lastIndex++; continue; }
      const a = abbr(m.findIndex((x, i) => i > 0 && x !== undefined) - 1);
      a.textContent = m[0];
      parts.push(s.slice(last, m.index), a);
      last = m.index + m[0].length;
    }
    if (parts.length) node.replaceWith(...parts, s.slice(last));
  }
  function inside(e, root) {
    for (let p = e.parentNode; p && p !== root; p = p.parentNode) if (rejected(p)) return true;
    return false;
  }
  function glossScripts(root) {
    root.querySelectorAll("sub, sup").forEach(el => {
      const prev = el.previousSibling;
      if (inside(el, root) || !prev || prev.nodeType !== 3) return;
      const s = prev.nodeValue, c = s.slice(-1);
      if (!(c in LETTER) || /[A-Za-z]/.test(s.slice(-2, -1))) return;
      const nodes = [el], next = el.nextSibling;
      if (next && next.nodeType === 1 && /^SU[BP]$/.test(next.nodeName)) nodes.push(next);
      const plusMinus = c === "P" && nodes.some(x => x.nodeName === "SUP");
      const a = abbr(INDEX.get(plusMinus ? "P_j^+/-" : LETTER[c]));
      prev.nodeValue = s.slice(0, -1);
      prev.after(a);
      a.append(c, ...nodes);
    });
  }
  function apply(root) {
    if (!root) return;
    glossScripts(root);
    textNodes(root).forEach(glossText);
  }
  return {apply};
})();
