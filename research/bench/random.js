// A seeded random number generator (mulberry32, Tommy Ettinger's public-domain generator), so
// generated classes and pages are the same from run to run and a failure can be reproduced.

/** A function returning numbers in [0, 1), the same sequence for the same `seed`. */
export function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
