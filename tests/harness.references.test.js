// Self-test of the reference comparison (expectMatchesReference and the record beside each
// reference): which rule applies, that a stale record fails, and that the change a loose
// allowance once let through (a one-pixel back-face rim; bench RESULTS, "Why screenshots compare
// exactly") fails against a current render.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { expectMatchesReference, decodePng, encodePng } from './harness/compare.js';
import { findChromium } from '../infra/chromium.js';
import { startLab } from '../infra/browser.js';
import { openPage, screenshot } from '../infra/open-page.js';
import { madeBy } from './harness/made-by.js';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-references-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

function image(width, height, rgba = [20, 40, 200, 255]) {
  const data = Buffer.alloc(width * height * 4);
  for (let i = 0; i < data.length; i += 4) data.set(rgba, i);
  return { width, height, data };
}

function paintBlock(img, x0, y0, size, rgba) {
  for (let y = y0; y < y0 + size; y++) {
    for (let x = x0; x < x0 + size; x++) img.data.set(rgba, (y * img.width + x) * 4);
  }
  return img;
}

describe('compare.js', () => {
  // update: false keeps these tests meaningful under `npm run references` (UPDATE=1).
  const dirs = () => {
    const base = fs.mkdtempSync(path.join(tmp, 'cmp-'));
    return { referencesDir: path.join(base, 'refs'), outputDir: path.join(base, 'out'), update: false };
  };
  const THIS = { browser: 'chromium 156.0.1.2', renderer: 'ANGLE (SwiftShader Device)' };
  const OTHER = { browser: 'chromium 157.0.3.4', renderer: 'ANGLE (SwiftShader Device)' };
  const SCENE = { page: 'phong.html', params: { mesh: 'cube', camera: '2,2,3' } };
  /** A reference `name` made by `made` in fresh folders; returns the options to compare with. */
  const withReference = (name, img, made = THIS, scene = SCENE) => {
    const opts = dirs();
    expectMatchesReference(encodePng(img), name, { ...opts, update: true, made, scene });
    return { ...opts, made: THIS, scene };
  };

  // [what, maker of the reference, the change, expected: rule or a message]
  const RULES = [
    ['identical, same maker', THIS, (img) => img, 'exact'],
    [
      'one pixel 1/255 off, same maker',
      THIS,
      (img) => paintBlock(img, 50, 50, 1, [21, 40, 200, 255]),
      /exact rule \(made by chromium 156\.0\.1\.2 on ANGLE \(SwiftShader Device\), as this run is.*\): 1 pixels \(0\.010%\) differ, by up to 1\/255/,
    ],
    ['alpha changed, same maker', THIS, (img) => paintBlock(img, 5, 5, 1, [20, 40, 200, 254]), /exact rule.*1 pixels/],
    [
      'an 8x8 block, same maker',
      THIS,
      (img) => paintBlock(img, 10, 10, 8, [250, 250, 250, 255]),
      /exact rule.*64 pixels \(0\.640%\) differ, by up to 230\/255/,
    ],
    ['identical, another browser version', OTHER, (img) => img, 'metric'],
    ['2x2 pixels white (0.04%), another browser version', OTHER, (img) => paintBlock(img, 50, 50, 2, [255, 255, 255, 255]), 'metric'],
    [
      'an 8x8 block (0.64%), another browser version',
      OTHER,
      (img) => paintBlock(img, 10, 10, 8, [250, 250, 250, 255]),
      /grading-metric rule \(default limits; reference made by chromium 157\.0\.3\.4 on .*, this run chromium 156\.0\.1\.2 on .*\): 0\.64% of pixels off by more than 8/,
    ],
    [
      'a uniform 10/255 shift, another renderer',
      { ...THIS, renderer: 'ANGLE (NVIDIA)' },
      () => image(100, 100, [30, 50, 210, 255]),
      /grading-metric rule.*100\.00% of pixels off/,
    ],
  ];
  for (const [what, maker, change, expected] of RULES) {
    test(`rule: ${what} -> ${typeof expected === 'string' ? `passes (${expected})` : 'fails'}`, () => {
      const opts = withReference('rule', image(100, 100), maker);
      const actual = encodePng(change(image(100, 100)));
      if (typeof expected === 'string') {
        assert.equal(expectMatchesReference(actual, 'rule', opts).rule, expected);
        assert.equal(fs.existsSync(path.join(opts.outputDir, 'rule.actual.png')), false);
        return;
      }
      assert.throws(
        () => expectMatchesReference(actual, 'rule', opts),
        (err) => {
          assert.match(err.message, expected);
          assert.match(
            err.message,
            /rule\.actual\.png[\s\S]*rule\.diff\.png[\s\S]*rebaseline with: npm run references \(or UPDATE=1 npm test\)/,
          );
          return true;
        },
      );
      assert.ok(fs.readFileSync(path.join(opts.outputDir, 'rule.actual.png')).equals(actual));
      const diff = decodePng(fs.readFileSync(path.join(opts.outputDir, 'rule.diff.png')));
      assert.deepEqual([diff.width, diff.height], [100, 100]);
    });
  }

  test('the exact rule marks every differing pixel red in the diff image', () => {
    const opts = withReference('marked', image(64, 64));
    assert.throws(() => expectMatchesReference(encodePng(paintBlock(image(64, 64), 12, 12, 1, [21, 40, 200, 255])), 'marked', opts));
    const diff = decodePng(fs.readFileSync(path.join(opts.outputDir, 'marked.diff.png')));
    const red = (x, y) => diff.data[(y * 64 + x) * 4] >= 128 && diff.data[(y * 64 + x) * 4 + 1] === 0;
    assert.equal(red(12, 12), true, 'the 1/255 pixel is marked');
    assert.equal(red(13, 12), false, 'its neighbour is not');
  });

  // [what, how the committed reference goes stale, message]
  const STALE = [
    [
      'no record beside the PNG',
      (opts) => fs.rmSync(path.join(opts.referencesDir, 'stale.json')),
      /has no record .*stale\.json of the browser that made it/,
    ],
    [
      'the PNG replaced without its record',
      (opts) => fs.writeFileSync(path.join(opts.referencesDir, 'stale.png'), encodePng(image(100, 100, [0, 0, 0, 255]))),
      /is stale: the PNG was changed without its record/,
    ],
    [
      "the scene's params edited",
      (opts) => {
        opts.scene = { ...SCENE, params: { ...SCENE.params, camera: '2,2,4' } };
      },
      /is stale: the scene's params changed since the reference was made: recorded \{"camera":"2,2,3","mesh":"cube"\}, now \{"camera":"2,2,4","mesh":"cube"\}/,
    ],
    [
      'the scene moved to another page',
      (opts) => {
        opts.scene = { ...SCENE, page: 'envMapping.html' };
      },
      /is stale: the record is of page phong\.html, the scene is on envMapping\.html/,
    ],
  ];
  for (const [what, spoil, message] of STALE) {
    test(`a stale record fails: ${what}`, () => {
      const opts = withReference('stale', image(100, 100));
      assert.equal(expectMatchesReference(encodePng(image(100, 100)), 'stale', opts).rule, 'exact');
      spoil(opts);
      assert.throws(() => expectMatchesReference(encodePng(image(100, 100)), 'stale', opts), message);
    });
  }

  test('size mismatch fails with a clear message', () => {
    const opts = withReference('size', image(32, 32));
    assert.throws(
      () => expectMatchesReference(encodePng(image(32, 16)), 'size', opts),
      /image size mismatch for "size": actual 32x16, reference 32x32/,
    );
    assert.ok(fs.existsSync(path.join(opts.outputDir, 'size.actual.png')));
  });

  test('missing reference fails and names the command to create it', () => {
    assert.throws(
      () => expectMatchesReference(encodePng(image(4, 4)), 'nothere', { ...dirs(), made: THIS }),
      /reference .*nothere\.png missing: run npm run references \(or UPDATE=1 npm test\) to create it/,
    );
  });

  test('without { made } it refuses to choose a rule', () => {
    assert.throws(
      () => expectMatchesReference(encodePng(image(4, 4)), 'x', dirs()),
      /harness record: expectMatchesReference needs \{ made: \{ browser, renderer \} \}/,
    );
  });

  test('update writes the reference and its record; REFERENCES_DIR / OUTPUT_DIR env select the folders', (t) => {
    const { referencesDir, outputDir } = dirs();
    const saved = { ...process.env };
    t.after(() => {
      for (const key of ['REFERENCES_DIR', 'OUTPUT_DIR', 'UPDATE']) {
        if (saved[key] === undefined) delete process.env[key];
        else process.env[key] = saved[key];
      }
    });
    Object.assign(process.env, { REFERENCES_DIR: referencesDir, OUTPUT_DIR: outputDir, UPDATE: '1' });
    const png = encodePng(image(16, 16));
    assert.equal(expectMatchesReference(png, 'sub/created', { made: THIS, scene: SCENE }).updated, true);
    const pngFile = path.join(referencesDir, 'sub/created.png');
    const record = JSON.parse(fs.readFileSync(path.join(referencesDir, 'sub/created.json'), 'utf8'));
    assert.deepEqual(
      { ...record, pixels: typeof record.pixels },
      {
        browser: THIS.browser,
        renderer: THIS.renderer,
        page: 'phong.html',
        params: { camera: '2,2,3', mesh: 'cube' },
        size: '16x16',
        pixels: 'string',
      },
    );
    const written = fs.statSync(pngFile).mtimeMs;
    assert.equal(
      expectMatchesReference(png, 'sub/created', { made: THIS, scene: SCENE }).updated,
      false,
      'identical reference and record left untouched',
    );
    assert.equal(
      expectMatchesReference(png, 'sub/created', { made: OTHER, scene: SCENE }).updated,
      true,
      'a new browser rewrites the record',
    );
    assert.equal(fs.statSync(pngFile).mtimeMs, written, '...but not the identical PNG');
    assert.equal(JSON.parse(fs.readFileSync(path.join(referencesDir, 'sub/created.json'), 'utf8')).browser, OTHER.browser);
    process.env.UPDATE = '0';
    assert.equal(expectMatchesReference(png, 'sub/created', { made: OTHER, scene: SCENE }).rule, 'exact');
    assert.equal(expectMatchesReference(png, 'sub/created', { made: THIS, scene: SCENE }).rule, 'metric');
  });

  test('bad names are refused', () => {
    assert.throws(() => expectMatchesReference(encodePng(image(2, 2)), '../escape', { ...dirs(), made: THIS }), /reference name/);
  });
});

const noBrowser = findChromium() ? false : 'Chromium not found (npm test installs it via tools/ensure-chromium.js; or set CHROMIUM_PATH)';

// The failure this harness exists to catch: the back-face pass once left a one-pixel #aaa000
// rim at the silhouette, under the pixelmatch allowance the references were then compared with,
// so every reference kept it unnoticed (bench RESULTS, "The stale back-face rim"). The sphere is
// far enough (camera 0,0,14: about 26 px across) that a full one-pixel rim is about as small a
// share of the image as that one; the axes are off so the silhouette is the mesh's alone.
describe('a stale reference fails', { skip: noBrowser }, () => {
  let lab;
  before(async () => {
    lab = await startLab();
  });
  after(() => lab?.close());

  const RIM = [0xaa, 0xa0, 0x00, 0xff];
  const BACKGROUND = [0x70, 0x70, 0x80];
  /** The render with its silhouette (mesh pixels next to the background) painted #aaa000; and how many. */
  function paintRim({ width, height, data }) {
    const isBackground = (x, y) => BACKGROUND.every((v, c) => data[(y * width + x) * 4 + c] === v);
    const out = Buffer.from(data);
    let painted = 0;
    for (let y = 1; y < height - 1; y++) {
      for (let x = 1; x < width - 1; x++) {
        if (isBackground(x, y)) continue;
        if (!(isBackground(x - 1, y) || isBackground(x + 1, y) || isBackground(x, y - 1) || isBackground(x, y + 1))) continue;
        out.set(RIM, (y * width + x) * 4);
        painted++;
      }
    }
    return { image: { width, height, data: out }, painted };
  }

  test('a current render with the old back-face rim painted on fails against it', async () => {
    const opened = await openPage(lab, 'phong.html', { axes: 0, camera: '0,0,14' });
    try {
      const png = await screenshot(opened.page);
      const opts = {
        referencesDir: path.join(tmp, 'rim-refs'),
        outputDir: path.join(tmp, 'rim-out'),
        made: await madeBy(lab, opened.page),
        scene: { page: 'phong.html', params: {} },
      };
      expectMatchesReference(png, 'phong/rim', { ...opts, update: true });
      assert.equal(expectMatchesReference(png, 'phong/rim', opts).rule, 'exact', 'the render itself passes');
      const { image: rimmed, painted } = paintRim(decodePng(png));
      const share = painted / (rimmed.width * rimmed.height);
      assert.ok(
        share > 0.0004 && share < 0.0008,
        `the rim should be about 0.06% of the pixels, like the old one; painted ${painted} (${(100 * share).toFixed(3)}%)`,
      );
      assert.throws(() => expectMatchesReference(encodePng(rimmed), 'phong/rim', opts), new RegExp(`exact rule.*: ${painted} pixels`));
    } finally {
      await opened.close();
    }
  });
});
