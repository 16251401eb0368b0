// The bench's rows per lesson page: the baselines (three.js's own
// materials), the lesson as written, each accuracy / speed variant the page offers, then the
// measuring rows: cost probes, floors (what a frame costs before any shading) and proposals.
// Each spec is built in the page by the bench's in-page module.

import { BASELINES } from './baselines.js';
import { PROBES, probesFor } from './probes.js';
import { PROPOSALS, proposalsFor } from './proposals.js';

export const PAGES = ['phong', 'normalMapping', 'envMapping'];

const VARIANTS = {
  phong: [
    { id: 'gouraud', label: 'Gouraud (per vertex)', kind: 'variant', spec: { shading: 'gouraud' }, url: { shading: 'gouraud' } },
    { id: 'mediump', label: 'mediump (fp16 EMULATED)', kind: 'variant', spec: { precision: 'mediump' }, url: { precision: 'mediump' } },
    { id: 'gamma22', label: 'pow(x, 2.2) instead of exact sRGB', kind: 'variant', spec: { srgb: 'gamma22' }, url: { srgb: 'gamma22' } },
    { id: 'sphere-16', label: 'sphere 16×8', kind: 'sphere', segments: 16, url: { sphereSegments: 16 } },
    { id: 'sphere-64', label: 'sphere 64×32 (generated)', kind: 'sphere', segments: 64, url: { sphereSegments: 64 } },
    { id: 'sphere-256', label: 'sphere 256×128', kind: 'sphere', segments: 256, url: { sphereSegments: 256 } },
    // Not a page choice: the step between, for the trade (is 64×32 more than 1024² needs?).
    { id: 'sphere-32', label: 'sphere 32×16 (bench only)', kind: 'sphere', segments: 32 },
  ],
  normalMapping: [
    { id: 'no-mipmaps', label: 'textures without mipmaps', kind: 'variant', spec: { mipmaps: false }, url: { mipmaps: 0 } },
    {
      id: 'normal-512',
      label: 'normal map 512 (instead of 1k)',
      kind: 'texture',
      uniform: 'normalMap',
      url: 'data/textures/earthNormalMap_512.png',
      params: { normalMap: 'data/textures/earthNormalMap_512.png' },
    },
    { id: 'mediump', label: 'mediump (fp16 EMULATED)', kind: 'variant', spec: { precision: 'mediump' }, url: { precision: 'mediump' } },
    { id: 'gamma22', label: 'pow(x, 2.2) instead of exact sRGB', kind: 'variant', spec: { srgb: 'gamma22' }, url: { srgb: 'gamma22' } },
  ],
  envMapping: [{ id: 'no-mipmaps', label: 'cube map without mipmaps', kind: 'variant', spec: { mipmaps: false }, url: { mipmaps: 0 } }],
};

// The page-level proposal (the lesson material's): no back-face pass where no back face can show.
const PAGE_PROPOSALS = [
  {
    id: 'proposal-no-back-pass',
    label: 'proposal C: lesson, back-face pass skipped (camera outside a closed mesh)',
    kind: 'no-back-faces',
  },
  { id: 'lesson+back', label: 'lesson with the back-face pass forced on (the page before proposal C)', kind: 'lesson', backFaces: true },
  // A (the derivative fallback as if/else) and B (drop the lessons' !gl_FrontFacing branch) are
  // left out: A gains nothing (the bench README's proposals) and the pages already do B.
  { id: 'proposal-all', label: 'proposals C + D', kind: 'proposal', proposal: 'unrolled', backFaces: false },
];

const FLOORS = [
  { id: 'flat', label: 'floor: flat colour (MeshBasicMaterial), back-face pass on', kind: 'flat', backFaces: true },
  { id: 'flat-front', label: 'floor: flat colour, no back-face pass (the cheapest shading there is)', kind: 'flat', backFaces: false },
  { id: 'empty', label: 'floor: no mesh (clear, axes, MSAA resolve, read)', kind: 'empty' },
];

/**
 * Row specs for one page. fragment: the lesson's fragment shader, to keep the probes and
 * proposals that apply to it. group: baseline | lesson | variant | probe | proposal | floor.
 */
export function rowsFor(lesson, fragment) {
  // The built-in alone, as a three.js app draws it (FrontSide, nothing else): the ratio base.
  // The first one also with the page's flat back-face pass, which the lesson rows include.
  const baselines = BASELINES[lesson].map((b) => ({
    id: b.id,
    label: b.label,
    kind: 'baseline',
    baseline: b.id,
    group: 'baseline',
    backFaces: false,
  }));
  const [first] = BASELINES[lesson];
  const withBackPass = {
    id: `${first.id}+back`,
    label: `${first.label} + a flat back-face pass`,
    kind: 'baseline',
    baseline: first.id,
    group: 'baseline',
    backFaces: true,
  };
  const applicable = new Set(proposalsFor(fragment));
  return [
    ...baselines,
    withBackPass,
    { id: 'lesson', label: 'lesson: per fragment, highp, exact sRGB', kind: 'lesson', group: 'lesson' },
    ...VARIANTS[lesson].map((v) => ({ ...v, group: 'variant' })),
    ...proposalsFor(fragment).map((p) => ({
      id: `proposal-${p}`,
      label: PROPOSALS[p].label,
      kind: 'proposal',
      proposal: p,
      group: 'proposal',
    })),
    ...PAGE_PROPOSALS.filter((p) => !p.proposal || applicable.has(p.proposal)).map((p) => ({ ...p, group: 'proposal' })),
    ...probesFor(fragment).map((p) => ({ id: `probe-${p}`, label: PROBES[p].label, kind: 'probe', probe: p, group: 'probe' })),
    ...FLOORS.map((f) => ({ ...f, group: 'floor' })),
  ];
}
