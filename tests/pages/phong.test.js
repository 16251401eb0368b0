// phong.html (handout, section 3): Blinn-Phong with Phong shading, reference screenshots.
import { describeScenes } from '../harness/scenes.js';
import { SCENES } from './scenes/phong.js';

describeScenes('phong.html', SCENES);
