// How far apart two displayed colours look, to people with normal vision and to dichromats: the
// inspector's flat colours (NaN, ±Inf, "not reached") must stay apart from each other and from
// its signed scale for every student (README "Inspector").
// - Dichromacy: Machado, Oliveira and Fernandes, "A Physiologically-based Model for Simulation of
//   Color Vision Deficiency", IEEE TVCG 15(6), 2009: severity 1.0 matrices of their table, applied
//   to linear RGB, the result clamped to the display's gamut.
// - Colour difference: CIEDE2000 (CIE 142-2001), as written out by Sharma, Wu and Dalal, "The
//   CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
//   mathematical observations", Color Res. Appl. 30(1), 2005 (kL = kC = kH = 1).
// - sRGB (IEC 61966-2-1) with its D65 white, to CIE XYZ and CIELAB (CIE 15:2004).
import { srgbDecode } from '../../research/reference/color.js';

/** The 3x3 matrices (row-major, on linear RGB) of each vision; `normal` changes nothing. */
export const VISIONS = {
  normal: [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ],
  protanopia: [
    [0.152286, 1.052583, -0.204868],
    [0.114503, 0.786281, 0.099216],
    [-0.003882, -0.048116, 1.051998],
  ],
  deuteranopia: [
    [0.367322, 0.860646, -0.227968],
    [0.280085, 0.672501, 0.047413],
    [-0.01182, 0.04294, 0.968881],
  ],
  tritanopia: [
    [1.255528, -0.076749, -0.178779],
    [-0.078411, 0.930809, 0.147602],
    [0.004733, 0.691367, 0.3039],
  ],
};

const clamp01 = (x) => Math.min(1, Math.max(0, x));
const times = (m, v) => m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);

// Linear sRGB -> XYZ (IEC 61966-2-1), and the D65 white it maps (1, 1, 1) to.
const TO_XYZ = [
  [0.4124, 0.3576, 0.1805],
  [0.2126, 0.7152, 0.0722],
  [0.0193, 0.1192, 0.9505],
];
const WHITE = times(TO_XYZ, [1, 1, 1]);

/** An encoded sRGB colour (each in [0, 1], as the screen shows it) as seen with `vision`: linear RGB. */
export function simulate(rgb, vision = 'normal') {
  const matrix = VISIONS[vision];
  if (!matrix) throw new Error(`colour-vision: no vision '${vision}'; use one of ${Object.keys(VISIONS).join(', ')}`);
  return times(matrix, rgb.map(srgbDecode)).map(clamp01);
}

/** Linear sRGB -> CIELAB [L*, a*, b*] relative to D65. */
export function labOf(linear) {
  const f = (t) => (t > (6 / 29) ** 3 ? Math.cbrt(t) : t / (3 * (6 / 29) ** 2) + 4 / 29);
  const [fx, fy, fz] = times(TO_XYZ, linear).map((c, i) => f(c / WHITE[i]));
  return [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)];
}

const rad = (deg) => (deg * Math.PI) / 180;
const deg = (r) => (r * 180) / Math.PI;

/** CIEDE2000 ΔE00 between two CIELAB colours (Sharma et al. 2005, equations 1-26). */
export function deltaE2000([L1, a1, b1], [L2, a2, b2]) {
  const C1 = Math.hypot(a1, b1);
  const C2 = Math.hypot(a2, b2);
  const Cbar7 = ((C1 + C2) / 2) ** 7;
  const G = 0.5 * (1 - Math.sqrt(Cbar7 / (Cbar7 + 25 ** 7)));
  const ap1 = (1 + G) * a1;
  const ap2 = (1 + G) * a2;
  const Cp1 = Math.hypot(ap1, b1);
  const Cp2 = Math.hypot(ap2, b2);
  const hue = (b, ap) => (b === 0 && ap === 0 ? 0 : (deg(Math.atan2(b, ap)) + 360) % 360);
  const hp1 = hue(b1, ap1);
  const hp2 = hue(b2, ap2);
  const dL = L2 - L1;
  const dC = Cp2 - Cp1;
  let dh = 0;
  if (Cp1 * Cp2 !== 0) dh = Math.abs(hp2 - hp1) <= 180 ? hp2 - hp1 : hp2 - hp1 > 180 ? hp2 - hp1 - 360 : hp2 - hp1 + 360;
  const dH = 2 * Math.sqrt(Cp1 * Cp2) * Math.sin(rad(dh / 2));
  const Lbar = (L1 + L2) / 2;
  const Cbar = (Cp1 + Cp2) / 2;
  let hbar = hp1 + hp2;
  if (Cp1 * Cp2 !== 0) hbar = Math.abs(hp1 - hp2) <= 180 ? hbar / 2 : hbar < 360 ? (hbar + 360) / 2 : (hbar - 360) / 2;
  const T =
    1 -
    0.17 * Math.cos(rad(hbar - 30)) +
    0.24 * Math.cos(rad(2 * hbar)) +
    0.32 * Math.cos(rad(3 * hbar + 6)) -
    0.2 * Math.cos(rad(4 * hbar - 63));
  const dTheta = 30 * Math.exp(-(((hbar - 275) / 25) ** 2));
  const Cbar7p = Cbar ** 7;
  const RC = 2 * Math.sqrt(Cbar7p / (Cbar7p + 25 ** 7));
  const SL = 1 + (0.015 * (Lbar - 50) ** 2) / Math.sqrt(20 + (Lbar - 50) ** 2);
  const SC = 1 + 0.045 * Cbar;
  const SH = 1 + 0.015 * Cbar * T;
  const RT = -Math.sin(rad(2 * dTheta)) * RC;
  return Math.sqrt((dL / SL) ** 2 + (dC / SC) ** 2 + (dH / SH) ** 2 + RT * (dC / SC) * (dH / SH));
}

/** ΔE00 between two displayed sRGB colours as someone with `vision` sees them. */
export const distance = (rgb1, rgb2, vision = 'normal') => deltaE2000(labOf(simulate(rgb1, vision)), labOf(simulate(rgb2, vision)));

/**
 * Every pair of `colours` ({ name: [r, g, b] }) under every vision, closest first: [{ a, b,
 * vision, distance }].
 */
export function pairDistances(colours) {
  const names = Object.keys(colours);
  const rows = [];
  for (const vision of Object.keys(VISIONS))
    for (let i = 0; i < names.length; i++)
      for (let j = i + 1; j < names.length; j++)
        rows.push({ a: names[i], b: names[j], vision, distance: distance(colours[names[i]], colours[names[j]], vision) });
  return rows.sort((p, q) => p.distance - q.distance);
}
