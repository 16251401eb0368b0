// Document fingerprints by winnowing, as MOSS computes them (S. Schleimer, D. S. Wilkerson,
// A. Aiken, "Winnowing: local algorithms for document fingerprinting", SIGMOD 2003): hash every
// k-gram of the token sequence, slide a window of w consecutive hashes along them and keep the
// smallest of each window (the rightmost on a tie), once per run of windows that keep the same
// one. Any run of at least w + k - 1 tokens two documents share yields a fingerprint both hold
// (the paper's guarantee), and a run shorter than k yields none (its noise threshold), while
// about 2 / (w + 1) of the k-grams are kept. The comparison with pages from elsewhere indexes them to find,
// among thousands of pages, the few worth comparing statement by statement.

export const WINNOW = { k: 8, w: 4 };

// FNV-1a, 32 bits (Fowler, Noll, Vo): a token's compared form to a number.
function hashText(text) {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

const tokenHashes = new Map(); // the same few hundred forms recur in every shader
function tokenHash(text) {
  let h = tokenHashes.get(text);
  if (h === undefined) {
    h = hashText(text);
    if (tokenHashes.size < 100_000) tokenHashes.set(text, h);
  }
  return h;
}

/** The k-gram hashes of `tokens` (compared forms), each mixed with `salt` (which shader it is). */
export function kgramHashes(tokens, salt = 0, k = WINNOW.k) {
  const n = tokens.length - k + 1;
  if (n <= 0) return tokens.length ? [mix(tokens.map(tokenHash), 0, tokens.length, salt)] : [];
  const hashes = tokens.map(tokenHash);
  const out = new Array(n);
  for (let i = 0; i < n; i++) out[i] = mix(hashes, i, k, salt);
  return out;
}

// A k-gram's hash from its tokens' (a multiplicative combination, then a final avalanche so the
// window minimum is not biased towards some tokens; murmur3's finaliser).
function mix(hashes, from, k, salt) {
  let h = salt >>> 0;
  for (let j = 0; j < k; j++) h = (Math.imul(h, 31) + hashes[from + j]) >>> 0;
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  h ^= h >>> 16;
  return h >>> 0;
}

/** The fingerprints winnowing keeps of `hashes` (a short document keeps its smallest). */
export function winnow(hashes, w = WINNOW.w) {
  const kept = new Set();
  if (hashes.length === 0) return kept;
  if (hashes.length <= w) {
    kept.add(Math.min(...hashes));
    return kept;
  }
  let min = -1;
  for (let end = w - 1; end < hashes.length; end++) {
    const start = end - w + 1;
    if (min < start) {
      // The old minimum left the window: scan it again (rightmost smallest).
      min = start;
      for (let i = start + 1; i <= end; i++) if (hashes[i] <= hashes[min]) min = i;
    } else if (hashes[end] <= hashes[min]) {
      min = end;
    }
    kept.add(hashes[min]);
  }
  return kept;
}

/** A shader's fingerprints: the winnowed k-grams of its tokens, salted by `salt`. */
export const fingerprints = (tokens, salt = 0) => winnow(kgramHashes(tokens, salt));

/** A shader id as a salt, so a vertex shader's k-gram never matches a fragment shader's. */
export const saltOf = (text) => hashText(text);
