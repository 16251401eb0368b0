// The inspector's colours (its COLOURS), as drawn, are told apart by everyone: NaN, +Inf,
// -Inf and the two ends of the signed scale at least 30 apart in CIEDE2000, every pair, for
// normal vision and under the Machado et al. 2009 simulation (severity 1) of protanopia,
// deuteranopia and tritanopia; the "not reached" checker's greys apart from all five. The
// measure itself (the colour-vision harness) is checked first against published values.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { VISIONS, simulate, labOf, deltaE2000, distance, pairDistances } from '../harness/colour-vision.js';
import { COLOURS } from '../../js/inspector/glsl.js';

// Sharma, Wu and Dalal 2005, table 1: seven of its pairs (L*a*b* pairs and ΔE00).
const SHARMA = [
  [[50, 2.6772, -79.7751], [50, 0, -82.7485], 2.0425],
  [[50, 0, 0], [50, -1, 2], 2.3669],
  [[50, 2.49, -0.001], [50, -2.49, 0.0011], 7.2195],
  [[50, 2.5, 0], [73, 25, -18], 27.1492],
  [[50, 2.5, 0], [50, 0, -2.5], 4.3065],
  [[60.2574, -34.0099, 36.2677], [60.4626, -34.1751, 39.4387], 1.2644],
  [[22.7233, 20.0904, -46.694], [23.0331, 14.973, -42.5619], 2.0373],
];
for (const [lab1, lab2, expected] of SHARMA) {
  test(`CIEDE2000 of ${JSON.stringify(lab1)} and ${JSON.stringify(lab2)} is ${expected} (Sharma et al. 2005)`, () => {
    assert.ok(Math.abs(deltaE2000(lab1, lab2) - expected) < 5e-5, String(deltaE2000(lab1, lab2)));
    assert.ok(Math.abs(deltaE2000(lab2, lab1) - expected) < 5e-5, 'not symmetric');
  });
}

test('sRGB to CIELAB: white, black and the primaries (IEC 61966-2-1, D65)', () => {
  const cases = [
    [
      [1, 1, 1],
      [100, 0, 0],
    ],
    [
      [0, 0, 0],
      [0, 0, 0],
    ],
    [
      [1, 0, 0],
      [53.24, 80.09, 67.2],
    ],
    [
      [0, 1, 0],
      [87.73, -86.18, 83.18],
    ],
    [
      [0, 0, 1],
      [32.3, 79.19, -107.86],
    ],
  ];
  for (const [rgb, expected] of cases) {
    const lab = labOf(simulate(rgb));
    lab.forEach((c, k) => assert.ok(Math.abs(c - expected[k]) < 0.05, `${rgb}: ${lab} not ${expected}`));
  }
});

test('the simulation keeps greys grey and merges what a dichromat confuses', () => {
  // Machado's matrices have rows summing to 1: a grey is seen as the same grey.
  for (const vision of Object.keys(VISIONS)) {
    const grey = simulate([0.5, 0.5, 0.5], vision);
    grey.forEach((c) => assert.ok(Math.abs(c - simulate([0.5, 0.5, 0.5])[0]) < 1e-5, `${vision}: ${grey}`));
  }
  // The colours the inspector had: NaN's pure green and the scale's orange are one colour to a
  // deuteranope, NaN and -Inf's pure red close; white and green are far apart to everyone else.
  assert.ok(distance([0, 1, 0], [1, 0.7, 0.1], 'deuteranopia') < 4);
  assert.ok(distance([0, 1, 0], [1, 0, 0], 'deuteranopia') < 20);
  assert.ok(distance([1, 1, 1], [0, 1, 0]) > 33);
  // Sky blue against a green is what a tritanope loses.
  assert.ok(distance([0, 0.6, 1], [0, 0.8, 0.4], 'tritanopia') < distance([0, 0.6, 1], [0, 0.8, 0.4]) / 4);
});

const DRAWN = {
  nan: COLOURS.nan,
  posInf: COLOURS.posInf,
  negInf: COLOURS.negInf,
  negative: COLOURS.negative,
  positive: COLOURS.positive,
};

test('NaN, +Inf, -Inf and the ends of the signed scale are at least 30 apart in CIEDE2000, every pair, for every vision', () => {
  const rows = pairDistances(DRAWN);
  assert.equal(rows.length, 10 * 4);
  const closest = rows[0];
  assert.ok(closest.distance >= 30, `${closest.a} and ${closest.b} are ${closest.distance.toFixed(1)} apart under ${closest.vision}`);
  // What they are: drawn as whole bytes, so the canvas shows exactly these colours.
  for (const rgb of Object.values(DRAWN)) rgb.forEach((c) => assert.equal(c * 255, Math.round(c * 255)));
});

test('the "not reached" checker greys are apart from NaN, the infinities and the scale ends for every vision', () => {
  // The checker's pattern tells it apart too; its greys alone are still 15 apart from each flat colour.
  for (const grey of COLOURS.missed) {
    for (const [name, rgb] of Object.entries(DRAWN)) {
      for (const vision of Object.keys(VISIONS)) {
        const d = distance([grey, grey, grey], rgb, vision);
        assert.ok(d >= 15, `grey ${grey} and ${name}: ${d.toFixed(1)} under ${vision}`);
      }
    }
  }
});
