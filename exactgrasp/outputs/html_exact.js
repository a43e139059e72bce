// Exact arithmetic of the teaching page (exactgrasp html): rationals on BigInt and sums of
// rational multiples of square roots, as exported by exactgrasp.outputs.html_exact.
//
// A rational is {n, d} with d > 0 and gcd(n, d) = 1. A real is a Map m -> rational meaning
// sum c_m sqrt(m), every m (a BigInt) a product of distinct elements of one coprime base
// (numbers.Radical): the representation is unique, so a real is zero iff the Map is empty after
// dropping zero coefficients, and sqrt(m1) sqrt(m2) = g sqrt(m1 m2 / g^2) with g = gcd(m1, m2)
// keeps every key such a product. A sign is decided by BigInt fixed-point square roots as an
// interval, the precision doubled until the interval excludes 0 (it must: the real is not zero).
// No float decides anything; Number copies only draw.
"use strict";
const Exact = (() => {
  const abs = x => (x < 0n ? -x : x);
  function gcd(a, b) {
    a = abs(a); b = abs(b);
    while (b) { [a, b] = [b, a % b]; }
    return a;
  }
  function Q(n, d = 1n) {
    if (d === 0n) throw new Error("division by zero");
    if (d < 0n) { n = -n; d = -d; }
    const g = gcd(n, d);
    return g > 1n ? {n: n / g, d: d / g} : {n, d};
  }
  const qadd = (a, b) => Q(a.n * b.d + b.n * a.d, a.d * b.d);
  const qmul = (a, b) => Q(a.n * b.n, a.d * b.d);
  const qsign = a => (a.n > 0n ? 1 : a.n < 0n ? -1 : 0);
  const qtext = a => (a.d === 1n ? String(a.n) : a.n + "/" + a.d);

  function parseQ(text) {  // "p/q" as exported by Python
    const [p, q] = text.split("/");
    return Q(BigInt(p), BigInt(q === undefined ? "1" : q));
  }
  function fromJSON(list) {
    const t = new Map();
    for (const [m, c] of list) t.set(BigInt(m), parseQ(c));
    return t;
  }
  function rational(q) {
    const t = new Map();
    if (q.n !== 0n) t.set(1n, q);
    return t;
  }
  function put(t, m, c) {
    const old = t.get(m);
    const v = old === undefined ? c : qadd(old, c);
    if (v.n === 0n) t.delete(m); else t.set(m, v);
  }
  function add(a, b) {
    const t = new Map(a);
    for (const [m, c] of b) put(t, m, c);
    return t;
  }
  function scale(a, q) {
    const t = new Map();
    if (q.n === 0n) return t;
    for (const [m, c] of a) t.set(m, qmul(c, q));
    return t;
  }
  const neg = a => scale(a, Q(-1n));
  const sub = (a, b) => add(a, neg(b));
  function mul(a, b) {
    const t = new Map();
    for (const [m1, c1] of a) {
      for (const [m2, c2] of b) {
        const g = gcd(m1, m2);
        put(t, (m1 / g) * (m2 / g), qmul(qmul(c1, c2), Q(g)));
      }
    }
    return t;
  }
  function isqrt(n) {  // floor(sqrt(n)), n >= 0
    if (n < 2n) return n;
    let x = 1n << (BigInt(n.toString(2).length) / 2n + 1n);  // >= sqrt(n)
    for (;;) {
      const y = (x + n / x) >> 1n;
      if (y >= x) return x;
      x = y;
    }
  }
  function sign(a) {
    if (a.size === 0) return 0;
    let D = 1n;
    for (const c of a.values()) D = D / gcd(D, c.d) * c.d;
    const ints = [...a].map(([m, c]) => [m, c.n * (D / c.d)]);
    if (ints.length === 1) return ints[0][1] > 0n ? 1 : -1;
    for (let P = 32n; P <= 1n << 24n; P *= 2n) {
      let lo = 0n, hi = 0n;
      for (const [m, k] of ints) {
        const M = m << (2n * P), s = isqrt(M), up = s * s === M ? s : s + 1n;
        if (k > 0n) { lo += k * s; hi += k * up; } else { lo += k * up; hi += k * s; }
      }
      if (lo > 0n) return 1;
      if (hi < 0n) return -1;
    }
    throw new Error("sign: undecided (the terms are not of one coprime base)");
  }
  const cmp = (a, b) => sign(sub(a, b));
  function approx(a) {  // a float copy, to draw and to print rounded
    let v = 0;
    for (const [m, c] of a) v += (Number(c.n) / Number(c.d)) * Math.sqrt(Number(m));
    return v;
  }
  function text(a) {  // exact, e.g. "5/2 + 5*sqrt(2)/4"
    if (a.size === 0) return "0";
    const parts = [...a].sort((x, y) => (x[0] < y[0] ? -1 : 1)).map(([m, c], k) => {
      const s = c.n < 0n ? "-" : "+", n = abs(c.n);
      const body = m === 1n ? String(n) + (c.d === 1n ? "" : "/" + c.d)
        : (n === 1n ? "" : n + "*") + "sqrt(" + m + ")" + (c.d === 1n ? "" : "/" + c.d);
      return (k === 0 ? (s === "-" ? "-" : "") : " " + s + " ") + body;
    });
    return parts.join("");
  }

  // A user's number, exactly: a decimal ("2.5", "-1.25e-3", ".5") or a fraction ("15/4");
  // anything else is refused with a message.
  const DEC = /^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$/;
  const FRAC = /^([+-]?)(\d+)\s*\/\s*(\d+)$/;
  const MAX_DIGITS = 400;
  function parseUser(raw) {
    const t = String(raw).trim();
    let m = FRAC.exec(t);
    if (m) {
      if (m[2].length + m[3].length > MAX_DIGITS) throw new Error("too many digits");
      if (/^0+$/.test(m[3])) throw new Error("\u201c" + t + "\u201d divides by zero");
      return Q((m[1] === "-" ? -1n : 1n) * BigInt(m[2]), BigInt(m[3]));
    }
    m = DEC.exec(t);
    const frac = m ? (m[3] || "") : "", digits = m ? m[2] + frac : "";
    if (!m || digits.length === 0) {
      throw new Error("\u201c" + t + "\u201d is not a number: give a decimal (2.5, " +
                      "-1.25e-3) or a fraction (15/4)");
    }
    const e = Number(m[4] || "0") - frac.length;
    if (digits.length > MAX_DIGITS || Math.abs(e) > MAX_DIGITS) throw new Error("too many digits");
    const n = (m[1] === "-" ? -1n : 1n) * BigInt(digits);
    return e >= 0 ? Q(n * 10n ** BigInt(e)) : Q(n, 10n ** BigInt(-e));
  }
  return {Q, qadd, qmul, qsign, qtext, fromJSON, rational, add, sub, neg, scale, mul, sign,
          cmp, approx, text, parseUser, isqrt};
})();
