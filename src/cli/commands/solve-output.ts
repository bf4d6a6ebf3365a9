/**
 * Output for `kinelab solve`: JSON lines written as bytes into one large buffer, and
 * numbers printed as JavaScript prints them (the shortest decimal that reads back as
 * the same double, Number.prototype.toString's layout), without making a string per
 * number. `--targets` prints tens of thousands of lines of 34 full-precision numbers;
 * String(x) and string concatenation cost more than the solves.
 *
 * The digits: for a double v = |x| the decimal scaling V = v · 10^k with V ∈ [10^16,
 * 10^17) is formed in double-double arithmetic (10^k exact as a sum of two doubles for
 * k ≤ 45, Dekker's exact product, an error far below 10^-12), and so is the half-gap
 * W to the neighbouring doubles, in the same units. Every number in (V − W, V + W)
 * reads back as v. The shortest output is the multiple of the largest power 10^j that
 * lies in that interval (17 − j significant digits), the one nearest V when there are
 * two. A decision closer than 10^-6 to a boundary or a tie, and every v outside
 * [10^-29, 10^17), falls back to String(x): so the text is always String(x)'s.
 */

import type { Io } from '../command';

const F64 = new Float64Array(1);
/** The number being printed, handed from number() to shortest(). */
const X = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
/** Veltkamp's splitter 2^27 + 1: a = a_hi + a_lo with 26-bit halves. */
const SPLIT = 134217729;
/** 10^k = P10_HI[k] + P10_LO[k] exactly, k = 0 … 45 (5^k < 2^106). */
const P10_HI = new Float64Array(46);
const P10_LO = new Float64Array(46);
/** Veltkamp's halves of P10_HI[k], for Dekker's product. */
const P10_HI_H = new Float64Array(46);
const P10_HI_L = new Float64Array(46);
/** 1 / 10^j (rounded), j = 0 … 8. */
const INV_P10 = new Float64Array(9);
for (let k = 0; k < 46; k++) {
  const exact = BigInt(10) ** BigInt(k);
  const b = Number(exact),
    t = SPLIT * b;
  P10_HI[k] = b;
  P10_LO[k] = Number(exact - BigInt(b));
  P10_HI_H[k] = t - (t - b);
  P10_HI_L[k] = b - P10_HI_H[k];
  if (k < 9) INV_P10[k] = 1 / b;
}
/** Half the gap above a double of biased exponent be: 2^(be − 1023 − 53) (used for be > 54). */
const HALF_GAP = new Float64Array(2048);
for (let be = 55; be < 2047; be++) HALF_GAP[be] = 2 ** (be - 1076);
const LOG10_2 = 0.3010299956639812;
/** "00" … "99" in ASCII: the digits of i are PAIRS[2i] and PAIRS[2i + 1]. */
const PAIRS = new Uint8Array(200);
for (let i = 0; i < 100; i++) {
  PAIRS[2 * i] = 48 + Math.floor(i / 10);
  PAIRS[2 * i + 1] = 48 + (i % 10);
}
/** Decisions closer than this (in units of the 17th digit) to a boundary go to String(x). */
const MARGIN = 1e-6;

/** `io`'s stdout as a bytes sink: io.stdoutBytes, or the bytes decoded as UTF-8 into io.stdout. */
export function bytesOut(io: Io): (bytes: Uint8Array) => void {
  return io.stdoutBytes ?? ((b) => io.stdout(Buffer.from(b.buffer, b.byteOffset, b.byteLength).toString('utf8')));
}

/**
 * Growing byte buffer of JSON text, handed over in large chunks: as bytes to
 * `bytesSink` when there is one (the chunk is given away and a fresh one allocated,
 * so nothing is copied or decoded), otherwise to `sink` as a string.
 */
export class JsonLines {
  private buf: Buffer;
  private pos = 0;
  /** ASCII only so far (then latin1 decoding is a plain copy). */
  private ascii = true;
  private readonly digits = new Uint8Array(20);

  /** `sink` takes the text when there is no `bytesSink` (one of the two is needed). */
  constructor(
    private readonly sink: ((text: string) => void) | undefined,
    private readonly chunk = 1 << 20,
    private readonly bytesSink?: (bytes: Uint8Array) => void,
  ) {
    if (!sink && !bytesSink) throw new Error('JsonLines needs a text sink or a bytes sink');
    this.buf = JsonLines.alloc(chunk);
  }

  /** Writes to an Io: as bytes when it takes them (Io.stdoutBytes), else as text. */
  static forIo(io: Io, chunk?: number): JsonLines {
    return new JsonLines(io.stdout, chunk, io.stdoutBytes);
  }

  /** Hands every chunk to `bytesSink` as bytes (a --threads chunk: the buffers are transferred). */
  static toBytes(bytesSink: (bytes: Uint8Array) => void, chunk?: number): JsonLines {
    return new JsonLines(undefined, chunk, bytesSink);
  }

  /** A chunk's buffer, with room for one line past the chunk size. Its own ArrayBuffer (no pool), so it can be transferred. */
  private static alloc(chunk: number): Buffer {
    return Buffer.allocUnsafeSlow(chunk + 4096);
  }

  /** Room for `n` more bytes (flushes full chunks; grows for one oversized line). */
  reserve(n: number): void {
    if (this.pos + n <= this.buf.length) return;
    if (this.pos >= this.chunk) this.flush();
    if (this.pos + n > this.buf.length) {
      const bigger = Buffer.allocUnsafeSlow(Math.max(2 * this.buf.length, this.pos + n));
      this.buf.copy(bigger, 0, 0, this.pos);
      this.buf = bigger;
    }
  }

  /** Ends a line; hands the text over once a chunk is full. */
  endLine(): void {
    this.byte(10);
    if (this.pos >= this.chunk) this.flush();
  }

  flush(): void {
    if (this.pos === 0) return;
    if (this.bytesSink) {
      // The sink owns the chunk from here on (it may still be queued for writing).
      const full = this.buf.subarray(0, this.pos);
      this.buf = JsonLines.alloc(this.chunk);
      this.pos = 0;
      this.bytesSink(full);
      return;
    }
    this.sink!(this.buf.toString(this.ascii ? 'latin1' : 'utf8', 0, this.pos));
    this.pos = 0;
  }

  byte(b: number): void {
    this.reserve(1);
    this.buf[this.pos++] = b;
  }

  /** Text known in advance (keys, punctuation), as UTF-8 bytes from utf8(). */
  bytes(b: Uint8Array): void {
    this.reserve(b.length);
    const { buf } = this;
    let p = this.pos;
    for (let i = 0; i < b.length; i++) buf[p++] = b[i];
    this.pos = p;
  }

  /** Text made once, as UTF-8 bytes for bytes(). */
  static utf8(text: string): Uint8Array {
    return Buffer.from(text, 'utf8');
  }

  /** Says that non-ASCII bytes will be written: call it before writing them, so every chunk is decoded as UTF-8. */
  notAscii(): void {
    this.ascii = false;
  }

  /** Bytes written and not yet handed over. */
  get length(): number {
    return this.pos;
  }

  /** A non-negative integer below 2^31. */
  int(n: number): void {
    if (!(n >= 0 && n < 2147483648 && n === Math.floor(n))) {
      this.text(String(n));
      return;
    }
    const d = this.digits;
    let a = n | 0,
      len = 0;
    do {
      const q = (a / 10) | 0;
      d[len++] = 48 + a - 10 * q;
      a = q;
    } while (a > 0);
    this.reserve(len);
    const { buf } = this;
    for (let i = len - 1; i >= 0; i--) buf[this.pos++] = d[i];
  }

  /** ASCII text. */
  text(s: string): void {
    this.reserve(s.length);
    for (let i = 0; i < s.length; i++) this.buf[this.pos++] = s.charCodeAt(i);
  }

  /** A finite number as JSON prints it (−0 as 0); null for NaN or ±Infinity. */
  number(x: number): void {
    if (x === 0) {
      this.byte(48);
      return;
    }
    if (!Number.isFinite(x)) {
      this.text('null');
      return;
    }
    this.reserve(32);
    // x goes over in X, not as an argument: a double passed to a call that is not
    // inlined is boxed (a heap allocation per number, 1.7 million for 50,000 targets).
    X[0] = x;
    if (!this.shortest()) this.text(String(x));
  }

  /** Writes the shortest round-trip text of the finite x = X[0] ≠ 0; false (nothing written) when unsure. */
  private shortest(): boolean {
    const x = X[0];
    const v = x < 0 ? -x : x;
    F64[0] = v;
    const be = U32[1] >>> 20; // biased exponent (v > 0: the sign bit is clear)
    if (be <= 54 || be === 0x7ff) return false; // subnormal, tiny (the half-gap would be subnormal), not finite
    const pow2 = (U32[1] & 0xfffff) === 0 && U32[0] === 0;
    const e2 = be - 1023; // v ∈ [2^e2, 2^(e2+1))
    // 10^k v ∈ [10^16, 10^18) for k = 16 − floor(e2 log10 2); one step down if ≥ 10^17.
    let k = 16 - Math.floor(e2 * LOG10_2);
    if (k < 0 || k > 45) return false;
    let hi: number, lo: number;
    for (let pass = 0; ; pass++) {
      // V = v (P_hi + P_lo): Dekker's exact product v P_hi = hi + err, plus v P_lo.
      hi = v * P10_HI[k];
      const t = SPLIT * v;
      const ah = t - (t - v),
        al = v - ah;
      const bh = P10_HI_H[k],
        bl = P10_HI_L[k];
      lo = ah * bh - hi + ah * bl + al * bh + al * bl + v * P10_LO[k];
      if (hi > 1e17 || (hi === 1e17 && lo >= 0)) {
        if (pass > 0 || k === 0) return false;
        k--;
        continue;
      }
      if (hi < 1e16 || (hi === 1e16 && lo < 0)) return false;
      break;
    }
    // Half the gap to the next double up, 2^(e2−53), and down (half that below a power of two), scaled.
    const half = HALF_GAP[be];
    const wHi = half * P10_HI[k] + half * P10_LO[k];
    const wLo = pow2 ? 0.5 * wHi : wHi;
    // V = A·10^8 + t with A an integer (9 digits) and t ∈ [0, 10^8) (error < 10^-8).
    // ⌊hi · 10^-8⌋ may be one off ⌊hi / 10^8⌋ (a multiply is faster than a divide): the tests below put it right.
    let A = Math.floor(hi * 1e-8);
    let B = hi - A * 1e8; // exact: A·10^8 (A·5^8 < 2^53) and the difference are representable
    if (B < 0) {
      A -= 1;
      B += 1e8;
    } else if (B >= 1e8) {
      A += 1;
      B -= 1e8;
    }
    let t = B + lo;
    if (t < 0) {
      A -= 1;
      t += 1e8;
    } else if (t >= 1e8) {
      A += 1;
      t -= 1e8;
    }
    if (A < 1e8 || A >= 1e9) return false;
    // The largest j with a multiple of 10^j in (V − wLo, V + wHi); j = 0 always has one (the width is > 1).
    let j = 0,
      r = 0,
      down = false;
    for (let jj = 0; jj <= 17; jj++) {
      let rr: number, up: number;
      if (jj <= 8) {
        const M = P10_HI[jj];
        // q may be one off ⌊t / M⌋ (a multiply, not a divide): rr is exact either way and put right below.
        const q = Math.floor(t * INV_P10[jj]);
        rr = t - q * M;
        if (rr < 0) rr += M;
        else if (rr >= M) rr -= M;
        up = M - rr;
      } else {
        // A multiple of 10^jj (> 10^8) is within W of V only when A mod 10^(jj−8) is 0 (and t ≈ 0) or all nines (and t ≈ 10^8).
        const a = A % P10_HI[jj - 8];
        rr = a === 0 ? t : Infinity;
        up = a === P10_HI[jj - 8] - 1 ? 1e8 - t : Infinity;
      }
      if (Math.abs(rr - wLo) <= MARGIN || Math.abs(up - wHi) <= MARGIN) return false;
      const inDown = rr < wLo,
        inUp = up < wHi;
      if (!inDown && !inUp) {
        if (jj === 0) return false;
        break;
      }
      if (inDown && inUp && Math.abs(rr - up) <= MARGIN) return false; // a tie: let String(x) choose
      j = jj;
      r = rr;
      down = inDown && (!inUp || rr < up);
    }
    // The chosen multiple C = A·10^8 + T of 10^j.
    let T: number;
    if (j <= 8) {
      const M = P10_HI[j];
      T = t - r; // exact: a multiple of 10^j
      if (!down) T += M;
      if (T >= 1e8) {
        A += 1;
        T -= 1e8;
      }
    } else {
      T = 0;
      if (!down) A = A - (A % P10_HI[j - 8]) + P10_HI[j - 8];
    }
    // C has p = 17 − j significant digits d1 … dp (or is 10^17: the one digit "1"), and
    // the value is 0.d1d2…dp × 10^n.
    if (A >= 1e9) this.layout(x < 0, 1, 18 - k, 1e8, 0);
    else this.layout(x < 0, 17 - j, 17 - k, A, T);
    return true;
  }

  /**
   * Number::toString's layout (ECMA-262) of the digits of C = A·10^8 + T (17 digits; A
   * = 10^8, T = 0 for the one digit "1"), of which the first p count, with value
   * 0.d1d2…dp × 10^n. The digits are written straight into the buffer where they end up
   * (one byte left of it where a decimal point goes in after n of them), so nothing is
   * copied but the n ≤ 21 digits before a point. reserve(32) has made room for all 17.
   */
  private layout(negative: boolean, p: number, n: number, A: number, T: number): void {
    const { buf } = this;
    let pos = this.pos;
    if (negative) buf[pos++] = 45; // -
    if (p <= n && n <= 21) {
      // ddd000: the digits, then zeros up to the point.
      digits17(buf, pos, A, T);
      for (let i = p; i < n; i++) buf[pos + i] = 48;
      pos += n;
    } else if (0 < n && n <= 21) {
      // dd.ddd: written one byte right, the n digits before the point moved back.
      digits17(buf, pos + 1, A, T);
      for (let i = 0; i < n; i++) buf[pos + i] = buf[pos + i + 1];
      buf[pos + n] = 46; // .
      pos += p + 1;
    } else if (-6 < n && n <= 0) {
      // 0.000ddd
      buf[pos++] = 48;
      buf[pos++] = 46;
      for (let i = n; i < 0; i++) buf[pos++] = 48;
      digits17(buf, pos, A, T);
      pos += p;
    } else {
      // d.ddde±x
      digits17(buf, pos + 1, A, T);
      buf[pos] = buf[pos + 1];
      if (p > 1) {
        buf[pos + 1] = 46;
        pos += p + 1;
      } else pos += 1;
      buf[pos++] = 101; // e
      let e = n - 1;
      buf[pos++] = e < 0 ? 45 : 43;
      if (e < 0) e = -e;
      if (e >= 100) {
        buf[pos++] = 48 + ((e / 100) | 0);
        e %= 100;
        buf[pos++] = 48 + ((e / 10) | 0);
        buf[pos++] = 48 + (e % 10);
      } else if (e >= 10) {
        buf[pos++] = 48 + ((e / 10) | 0);
        buf[pos++] = 48 + (e % 10);
      } else buf[pos++] = 48 + e;
    }
    this.pos = pos;
  }
}

/**
 * The 17 digits of A·10^8 + T (A < 10^9 with 9 digits, T < 10^8 with 8) into
 * buf[at … at + 17), two at a time from PAIRS. q = ⌊a · 0.01⌋ is ⌊a / 100⌋ for
 * 0 ≤ a < 2^31: the double 0.01 is a hair above 1/100, so a multiple of 100 is not
 * rounded down, and the excess (below 10^-9) cannot carry a remainder of 99 over the
 * next integer (checked for every a < 10^9).
 */
function digits17(buf: Uint8Array, at: number, A: number, T: number): void {
  let a = A | 0;
  for (let i = at + 7; i > at; i -= 2) {
    const q = (a * 0.01) | 0;
    const r = (a - 100 * q) << 1;
    buf[i] = PAIRS[r];
    buf[i + 1] = PAIRS[r + 1];
    a = q;
  }
  buf[at] = 48 + a;
  let b = T | 0;
  for (let i = at + 15; i > at + 8; i -= 2) {
    const q = (b * 0.01) | 0;
    const r = (b - 100 * q) << 1;
    buf[i] = PAIRS[r];
    buf[i + 1] = PAIRS[r + 1];
    b = q;
  }
}

let scratchText = '';
const scratch = new JsonLines((text) => {
  scratchText = text;
}, 64);

/** The text JsonLines.number writes for x (for tests and single values). */
export function numberText(x: number): string {
  scratch.number(x);
  scratch.flush();
  return scratchText;
}
