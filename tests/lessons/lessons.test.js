// The lessons' float64 checks, in one process so that they share one browser per engine
// (shared-labs): phong.html and normalMapping.html against the handout's formulas, and
// envMapping.html against three.js's reflection. Each module holds its own tests.
import { after } from 'node:test';
import { closeSharedLabs } from '../harness/shared-labs.js';
import './phong-analytic.js';
import './normalmap-analytic.js';
import './envmap-threejs.js';

after(closeSharedLabs);
