// The shared layer under the lesson pages: what a page imports, re-exported.
export { startLab } from './lab.js';
