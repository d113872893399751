// The renderer in real Chromium (SwiftShader), through e2e/harness/renderer.html: GPU skinning against the
// skeleton package's CPU skinning, bone counts, LBS vs DQS, heat-map colours, picking, context restore.
import { test, expect, type Page } from '@playwright/test';
import { HARNESS_PORT } from '../playwright.config';

test.describe.configure({ mode: 'serial' });

let page: Page;

test.beforeAll(async ({ browser }) => {
  page = await browser.newPage({ viewport: { width: 400, height: 300 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(`http://localhost:${HARNESS_PORT}/renderer.html`);
  await page.waitForFunction(() => document.title === 'renderer harness ready', null, { timeout: 90_000 });
});

test.afterAll(async () => {
  await page.close();
});

const models = [
  { name: 'RiggedSimple', url: '/assets/RiggedSimple/glTF-Binary/RiggedSimple.glb', times: [0.4, 1.2, 2.0] },
  { name: 'CesiumMan', url: '/assets/CesiumMan/glTF-Binary/CesiumMan.glb', times: [0.3, 1.0, 1.7] },
  { name: 'Fox', url: '/assets/Fox/glTF-Binary/Fox.glb', times: [0.2, 0.5, 0.9] },
];

for (const model of models) {
  test(`${model.name}: GPU silhouette matches CPU-skinned positions (IoU ≥ 0.99) at ${model.times.length} times`, async () => {
    const results = await page.evaluate(async ({ url, times }) => {
      const info = await window.harness.loadModel(url);
      return times.map((t) => {
        window.harness.pose(0, Math.min(t, info.clips[0].duration));
        window.harness.frame();
        return window.harness.silhouetteIoU('linear');
      });
    }, model);
    for (const r of results) {
      expect(r.a).toBeGreaterThan(1500); // the model covers a real part of the 256×256 canvas
      expect(r.iou).toBeGreaterThanOrEqual(0.99);
    }
    expect(await page.evaluate(() => window.harness.glError())).toBe(0);
  });
}

test('a 1,000-bone rig draws, deforms when its bones turn, and matches CPU skinning', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    const info = h.loadCylinder({ bones: 1000, rings: 500, segments: 12 });
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4.5 });
    h.render({ grid: false, bones: { visible: false, xray: false, style: 'octahedral', selected: [], active: null } });
    const rest = h.pixels();
    const restIoU = h.silhouetteIoU('linear');
    for (let b = 1; b < 1000; b++) h.rotateBone(`B${b}`, [0, 0, 1], 0.25);
    h.render({ grid: false, bones: { visible: false, xray: false, style: 'octahedral', selected: [], active: null } });
    const changed = h.changedPixels(rest);
    return {
      info,
      changed,
      restIoU,
      bentIoU: h.silhouetteIoU('linear'),
      bentDq: h.silhouetteIoU('dualQuaternion'),
      error: h.glError(),
    };
  });
  expect(r.info.joints).toBe(1000);
  expect(r.restIoU.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.changed).toBeGreaterThan(3000);
  // Joints 256 and above live in later rows of the joint texture: the curl only matches if they are read right.
  expect(r.bentIoU.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.bentDq.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.error).toBe(0);
});

test('8 influences (two JOINTS/WEIGHTS sets) skin like the CPU, LBS and DQS', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 12, influences: 8 });
    for (let b = 1; b < 12; b++) h.rotateBone(`B${b}`, [0, 0, 1], 9);
    h.frame();
    return { lbs: h.silhouetteIoU('linear'), dqs: h.silhouetteIoU('dualQuaternion') };
  });
  expect(r.lbs.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.dqs.iou).toBeGreaterThanOrEqual(0.99);
});

test('the skinning shader reads only the weight slots the data uses (1, 2, 4 or 8), and skins like the CPU', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    const bend = () => {
      for (let b = 1; b < 6; b++) h.rotateBone(`B${b}`, [0, 0, 1], 20);
      h.frame();
      return { lbs: h.silhouetteIoU('linear').iou, dqs: h.silhouetteIoU('dualQuaternion').iou };
    };
    const cases: Record<string, { slots: number[][]; lbs: number; dqs: number }> = {};
    const run = (name: string, load: () => void) => {
      load();
      cases[name] = { ...bend(), slots: h.shaderInfluences() };
    };
    // Hard weights: every vertex on one bone, the weight in the first slot.
    run('one', () => h.loadCylinder({ bones: 6, blend: 0 }));
    // Blends between the two nearest bones.
    run('two', () => h.loadCylinder({ bones: 6 }));
    // The same blend with the first slot's weight moved to the fourth: the shader must read 4 slots.
    run('fourth', () => h.loadCylinderInSlot({ bones: 6 }, 3));
    run('eight', () => h.loadCylinder({ bones: 6, influences: 8 }));
    // 8 slots in the file, the weight on the second set alone.
    run('fifth', () => h.loadCylinderInSlot({ bones: 6, influences: 8, blend: 0 }, 4));
    return cases;
  });
  expect(r.one.slots).toEqual([[1]]);
  expect(r.two.slots).toEqual([[2]]);
  expect(r.fourth.slots).toEqual([[4]]);
  expect(r.eight.slots).toEqual([[8]]);
  expect(r.fifth.slots).toEqual([[8]]);
  for (const c of Object.values(r)) {
    expect(c.lbs).toBeGreaterThanOrEqual(0.99);
    expect(c.dqs).toBeGreaterThanOrEqual(0.99);
  }
});

test('a rig of more joints than one block of the joint texture (1,500) skins like the CPU', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 1500, rings: 600, segments: 10 });
    for (let b = 1; b < 1500; b++) h.rotateBone(`B${b}`, [0, 0, 1], 0.18);
    h.frame();
    return { lbs: h.silhouetteIoU('linear'), dqs: h.silhouetteIoU('dualQuaternion'), error: h.glError() };
  });
  // Joints 1,024 and above are in the texture's second block of columns.
  expect(r.lbs.a).toBeGreaterThan(1500);
  expect(r.lbs.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.dqs.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.error).toBe(0);
});

test('programs compile without the page waiting: only what a frame draws, the status read when first drawn', async () => {
  const [made, shown, drawn, ghosts] = await page.evaluate(() => window.harness.programLinks());
  // Made: the grid's line and the bones' programs start compiling; nothing waits for them.
  expect(made).toEqual({ links: 2, waits: 0 });
  // A document shown: the one mesh variant it draws starts too (no program with every feature, no points).
  expect(shown).toEqual({ links: 3, waits: 0 });
  // The first frame waits for the three it draws with, once each.
  expect(drawn).toEqual({ links: 3, waits: 3 });
  // Bones-only ghosts bring the point program, when first drawn.
  expect(ghosts).toEqual({ links: 4, waits: 4 });
});

test('8 morph targets deform on the GPU as on the CPU', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2, morphTargets: 8 });
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
    const none = h.silhouetteIoU('linear');
    h.setMorphWeights([1, 0, 1, 0.5, 0, 1, 0, 1]);
    h.rotateBone('B1', [0, 0, 1], 30);
    const some = h.silhouetteIoU('linear');
    return { none, some };
  });
  expect(r.none.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.some.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.some.a).toBeGreaterThan(r.none.a * 1.05); // bands pushed out 20% cover more pixels
});

test('DQS and LBS differ visibly at a strongly bent joint and agree on a rigid one', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2, blend: 0.8 });
    h.rotateBone('B1', [0, 0, 1], 120);
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
    const bent = h.skinningDifference();
    const bentDq = h.silhouetteIoU('dualQuaternion');
    // Hard weights (each vertex follows one bone): a rigid joint, where both methods are the same motion.
    h.loadCylinder({ bones: 2, blend: 0 });
    h.rotateBone('B1', [0, 0, 1], 120);
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
    return { bent, bentDq, rigid: h.skinningDifference() };
  });
  // LBS collapses the elbow (candy-wrapper/volume loss); DQS keeps it round.
  expect(r.bent.differing / r.bent.covered).toBeGreaterThan(0.02);
  expect(r.bentDq.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.rigid.differing / r.rigid.covered).toBeLessThan(0.002);
});

test('the heat-map shows weight 1 red, weight 0 its own dark colour, small weights blue', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2, blend: 0.8, rings: 64 });
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
    const weights = h.skinWeightsOf(0, 0, 'B1');
    // Front-facing side vertices (the ring vertex facing +Z is every 24th, starting at 0).
    const front = weights.map((w, v) => ({ w, v })).filter(({ v }) => v % 24 === 0 && v < 24 * 65);
    const pick = (test: (w: number) => boolean) =>
      front.filter(({ w }) => test(w))[2] ?? front.find(({ w }) => test(w));
    const one = pick((w) => w === 1),
      zero = pick((w) => w === 0);
    const small = front.find(({ w }) => w > 0.02 && w < 0.12)!;
    h.render({
      grid: false,
      weights: { mode: 'bone', bone: 'B1' },
      bones: { visible: false, xray: false, style: 'octahedral', selected: [], active: null },
    });
    const at = (v: number) => {
      const p = h.projectVertex(0, 0, v);
      return h.pixelAt(p.x, p.y);
    };
    return { one: at(one.v), zero: at(zero.v), small: at(small.v), smallWeight: small.w };
  });
  const [r1, g1, b1] = r.one;
  expect(r1).toBeGreaterThan(150);
  expect(g1).toBeLessThan(60);
  expect(b1).toBeLessThan(60);
  const [r0, g0, b0] = r.zero;
  expect(Math.max(r0, g0, b0)).toBeLessThan(80); // dark
  expect(b0).toBeGreaterThan(r0); // and bluish grey
  const [rs, gs, bs] = r.small;
  expect(bs).toBeGreaterThan(150); // a small weight is saturated blue, far from the zero colour
  expect(bs - b0).toBeGreaterThan(90);
  expect(rs).toBeLessThan(60);
  expect(gs).toBeLessThan(150);
});

test('the heat-map shows a rigid mesh fully weighted to the bone that carries it', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadBox();
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 5 });
    const bones = { visible: false, xray: false, style: 'octahedral' as const, selected: [], active: null };
    const centre = h.project([0, 1, 0.5]);
    h.render({ grid: false, bones, weights: { mode: 'bone', bone: 'Holder' } });
    const carrier = h.pixelAt(centre.x, centre.y);
    h.render({ grid: false, bones, weights: { mode: 'bone', bone: 'Arm' } });
    return { carrier, other: h.pixelAt(centre.x, centre.y) };
  });
  expect(r.carrier[0]).toBeGreaterThan(150);
  expect(r.carrier[2]).toBeLessThan(60);
  expect(Math.max(...r.other.slice(0, 3))).toBeLessThan(80);
});

test('picking returns the expected triangle, barycentrics, nearest vertex and exit point', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadBox(); // unit box centred on (0, 1, 0); face +Z is triangles 0 (below its diagonal) and 1
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 5 });
    h.render({});
    const right = h.project([0.3, 0.9, 0.5]);
    const left = h.project([-0.3, 1.1, 0.5]);
    const a = h.pick(right.x, right.y);
    const b = h.pick(left.x, left.y);
    const miss = h.pick(5, 5);
    // Turn the bone carrying the box by 45° about Y: the ray through the centre now meets an edge-on corner.
    h.rotateBone('Arm', [0, 1, 0], 45);
    const size = {
      w: document.querySelector('canvas')!.clientWidth,
      h: document.querySelector('canvas')!.clientHeight,
    };
    const centre = h.pick(size.w / 2, size.h / 2);
    return { a, b, miss, centre };
  });
  expect(r.miss).toBeNull();
  expect(r.a).not.toBeNull();
  const a = r.a!;
  expect(a.instance).toBe(0);
  expect(a.triangle).toBe(0);
  expect(a.point[0]).toBeCloseTo(0.3, 3);
  expect(a.point[1]).toBeCloseTo(0.9, 3);
  expect(a.point[2]).toBeCloseTo(0.5, 3);
  expect(a.exitPoint![2]).toBeCloseTo(-0.5, 2);
  expect(a.barycentric.reduce((s, x) => s + x, 0)).toBeCloseTo(1, 6);
  expect(a.nearestVertex).toBe(1); // corner (0.5, -0.5) of the face
  expect(a.distance).toBeCloseTo(Math.hypot(0.3, -0.1, 4.5), 3);
  expect(r.b!.triangle).toBe(1);
  expect(r.b!.nearestVertex).toBe(3); // corner (-0.5, 0.5)
  // Posed: the centre ray meets the vertical edge at z = √½ and leaves through the opposite edge.
  expect(r.centre!.point[2]).toBeCloseTo(Math.SQRT1_2, 2);
  expect(r.centre!.exitPoint![2]).toBeCloseTo(-Math.SQRT1_2, 2);
});

test('picking a bent limb gives the exit point on its far side, and bones pick by screen distance', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2 });
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
    h.render({});
    const p = h.project([0, 0.5, 0]);
    const hit = h.pick(p.x, p.y);
    const upper = h.project([0, 1.5, 0]);
    const lower = h.project([0.02, 0.4, 0]);
    return { hit, upper: h.pickBone(upper.x, upper.y), lower: h.pickBone(lower.x, lower.y), none: h.pickBone(3, 3) };
  });
  const hit = r.hit!;
  expect(hit.point[2]).toBeGreaterThan(0.24);
  expect(hit.exitPoint![2]).toBeLessThan(-0.24);
  // Both on the ray from the eye (0, 1, 4) through (0, 0.5, 0): x = 0, y = 0.5 + z / 8.
  for (const q of [hit.point, hit.exitPoint!]) {
    expect(q[0]).toBeCloseTo(0, 2);
    expect(q[1]).toBeCloseTo(0.5 + q[2] / 8, 2);
  }
  // The midpoint of entry and exit is inside the limb, on its axis: where a joint would go.
  expect((hit.point[2] + hit.exitPoint![2]) / 2).toBeCloseTo(0, 2);
  expect(r.upper).toBe('B1');
  expect(r.lower).toBe('B0');
  expect(r.none).toBeNull();
});

test('painted weights re-upload: the GPU follows the edited weights, and picking too', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2 });
    h.rotateBone('B1', [0, 0, 1], 90);
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 5 });
    const bent = h.silhouetteIoU('linear');
    const top = h.project([0, 1.8, 0]);
    const before = h.pick(top.x, top.y);
    h.paintAll(0); // everything on the lower bone: the cylinder stands straight again
    const painted = h.silhouetteIoU('linear');
    return { bent, painted, before, after: h.pick(top.x, top.y) };
  });
  expect(r.bent.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.painted.iou).toBeGreaterThanOrEqual(0.99); // against the new runtime: a stale GPU copy would still be bent
  expect(r.before).toBeNull(); // the bent upper half is not where the straight top was
  expect(r.after).not.toBeNull();
});

test('an edit re-uploads only what it changed: a rename nothing, new weights the weights, new positions the primitive', async () => {
  const r = await page.evaluate(async () => {
    const h = window.harness;
    await h.loadModel('/assets/CesiumMan/glTF-Binary/CesiumMan.glb');
    h.pose(0, 0.5);
    h.frame();
    h.render({});
    const before = h.pixels();
    const rename = h.edit('rename');
    h.render({});
    const renamedChanged = h.changedPixels(before);
    const weights = h.edit('weights');
    const weightsIoU = h.silhouetteIoU('linear').iou;
    const geometry = h.edit('geometry');
    const geometryIoU = h.silhouetteIoU('linear').iou;
    return { rename, renamedChanged, total: before.length / 4, weights, weightsIoU, geometry, geometryIoU };
  });
  const delta = (e: typeof r.rename) => ({
    primitives: e.after.primitivesUploaded - e.before.primitivesUploaded,
    skins: e.after.skinsReuploaded - e.before.skinsReuploaded,
    images: e.after.imagesDecoded - e.before.imagesDecoded,
  });
  expect(r.rename.before.imagesDecoded).toBeGreaterThan(0); // CesiumMan's texture was decoded on load
  expect(delta(r.rename)).toEqual({ primitives: 0, skins: 0, images: 0 });
  expect(r.renamedChanged / r.total).toBeLessThan(0.001); // the same picture
  expect(delta(r.weights)).toEqual({ primitives: 0, skins: 1, images: 0 });
  expect(r.weightsIoU).toBeGreaterThanOrEqual(0.99);
  expect(delta(r.geometry)).toEqual({ primitives: 1, skins: 0, images: 0 });
  expect(r.geometryIoU).toBeGreaterThanOrEqual(0.99);
});

test('a cancelled paint stroke draws the weights the document has again, not the stroke’s', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2 });
    h.rotateBone('B1', [0, 0, 1], 90);
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 5 });
    h.paintAndCancel(0); // the stroke would stand the cylinder straight; cancelled, it is bent again
    return h.silhouetteIoU('linear');
  });
  expect(r.iou).toBeGreaterThanOrEqual(0.99);
});

test('a rigid mesh hanging under a bone follows it', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadBox();
    h.setCamera({ yaw: 0.4, pitch: 0.3, target: [0, 1, 0], distance: 5 });
    const rest = h.silhouetteIoU('linear');
    h.render({ grid: false });
    const before = h.pixels();
    h.rotateBone('Arm', [0, 0, 1], 30);
    h.rotateBone('Arm', [1, 0, 0], 20);
    const turned = h.silhouetteIoU('linear');
    h.render({ grid: false });
    return { rest, turned, changed: h.changedPixels(before) };
  });
  expect(r.rest.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.turned.iou).toBeGreaterThanOrEqual(0.99);
  expect(r.changed).toBeGreaterThan(300);
});

test('back faces are culled unless the material is double-sided; a mirroring node or skin turns the front side; picking hits what is drawn', async () => {
  const covered = await page.evaluate(() => {
    const h = window.harness;
    const seen = (options: { doubleSided: boolean; mirrored: boolean; skinned?: boolean }, yaw: number) => {
      h.loadQuad(options);
      h.setCamera({ yaw, pitch: 0, target: [0, 0, 0], distance: 3 });
      h.render({ silhouette: true, grid: false });
      let n = 0;
      const px = h.pixels();
      for (let i = 0; i < px.length; i += 4) if (px[i] > 128) n++;
      // A click on the middle of the canvas: the quad's centre.
      const canvas = document.querySelector('canvas')!;
      const hit = h.pick(canvas.clientWidth / 2, canvas.clientHeight / 2) !== null;
      return { n, hit };
    };
    return {
      front: seen({ doubleSided: false, mirrored: false }, 0),
      back: seen({ doubleSided: false, mirrored: false }, Math.PI),
      doubleBack: seen({ doubleSided: true, mirrored: false }, Math.PI),
      mirroredFront: seen({ doubleSided: false, mirrored: true }, 0),
      mirroredBack: seen({ doubleSided: false, mirrored: true }, Math.PI),
      skinMirroredFront: seen({ doubleSided: false, mirrored: true, skinned: true }, 0),
      skinMirroredBack: seen({ doubleSided: false, mirrored: true, skinned: true }, Math.PI),
    };
  });
  expect(covered.front.n).toBeGreaterThan(2000);
  expect(covered.back.n).toBe(0);
  expect(covered.doubleBack.n).toBe(covered.front.n);
  expect(covered.mirroredFront.n).toBe(covered.front.n);
  expect(covered.mirroredBack.n).toBe(0);
  expect(covered.skinMirroredFront.n).toBe(covered.front.n);
  expect(covered.skinMirroredBack.n).toBe(0);
  // The brush and clicks reach exactly the faces drawn: none through the culled back of a single-sided card.
  expect(Object.fromEntries(Object.entries(covered).map(([k, v]) => [k, v.hit]))).toEqual({
    front: true,
    back: false,
    doubleBack: true,
    mirroredFront: true,
    mirroredBack: false,
    skinMirroredFront: true,
    skinMirroredBack: false,
  });
});

test('bones draw over the mesh in x-ray, the active bone highlighted; frame-selected fits a bone', async () => {
  const r = await page.evaluate(() => {
    const h = window.harness;
    h.loadCylinder({ bones: 2 });
    h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
    const bones = (active: string | null, xray: boolean) => ({
      visible: true,
      xray,
      style: 'octahedral' as const,
      selected: ['B0'],
      active,
    });
    // Sample the octahedron's widest point (10% along the bone) where it is nearest the viewer.
    const upper = h.project([0, 1.1, 0.09]);
    const lower = h.project([0, 0.1, 0.09]);
    h.render({ grid: false, bones: bones('B1', true) });
    const xray = { upper: h.pixelAt(upper.x, upper.y), lower: h.pixelAt(lower.x, lower.y) };
    h.render({ grid: false, bones: bones('B1', false) });
    const hidden = h.pixelAt(upper.x, upper.y);
    const framed = h.frameBones(['B1']);
    const head = h.project([0, 1, 0]),
      tail = h.project([0, 1.5, 0]); // a leaf: half its parent's length
    return { xray, hidden, framed, head, tail };
  });
  const [ur, ug, ub] = r.xray.upper;
  expect(ur).toBeGreaterThan(ub + 60); // active: orange
  expect(ug).toBeGreaterThan(ub);
  const [lr, , lb] = r.xray.lower;
  expect(lb).toBeGreaterThan(lr + 40); // selected: blue
  // Without x-ray the bone is inside the cylinder: the mesh's grey shows.
  expect(Math.abs(r.hidden[0] - r.hidden[2])).toBeLessThan(30);
  expect(r.framed).toBe(true);
  // Framing B1 (from y = 1 to 1.5) puts it mid-canvas, filling a good part of the height.
  expect(r.head.y - r.tail.y).toBeGreaterThan(100);
  expect((r.head.y + r.tail.y) / 2).toBeCloseTo(128, -1);
});

test('mouse controls orbit, pan and zoom the camera', async () => {
  await page.evaluate(() => {
    window.harness.loadCylinder({ bones: 2 });
    window.harness.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 4 });
  });
  const box = (await page.locator('canvas').boundingBox())!;
  const cx = box.x + box.width / 2,
    cy = box.y + box.height / 2;
  const start = await page.evaluate(() => window.harness.camera());
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 40, cy + 20, { steps: 4 });
  await page.mouse.up();
  const orbited = await page.evaluate(() => window.harness.camera());
  // Blender's orbit rate, 0.4° per pixel: the 40 px right turns 16°, the 20 px down tilts 8°.
  const degree = Math.PI / 180;
  expect(orbited.yaw).toBeCloseTo(start.yaw - 40 * 0.4 * degree, 5);
  expect(orbited.pitch).toBeCloseTo(start.pitch + 20 * 0.4 * degree, 5);
  expect(orbited.target).toEqual(start.target);
  await page.mouse.move(cx, cy);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(cx + 30, cy, { steps: 3 });
  await page.mouse.up({ button: 'right' });
  const panned = await page.evaluate(() => window.harness.camera());
  expect(Math.hypot(...panned.target.map((t, i) => t - orbited.target[i]))).toBeGreaterThan(0.05);
  expect(panned.yaw).toBe(orbited.yaw);
  await page.mouse.wheel(0, 300);
  await expect.poll(() => page.evaluate(() => window.harness.camera().distance)).toBeGreaterThan(panned.distance * 1.2);
  expect((await page.evaluate(() => window.harness.camera())).changes).toBeGreaterThan(start.changes + 5);
});

test('a lost WebGL context is restored with the document re-uploaded', async () => {
  const r = await page.evaluate(async () => {
    const h = window.harness;
    await h.loadModel('/assets/CesiumMan/glTF-Binary/CesiumMan.glb');
    h.pose(0, 0.5);
    h.frame();
    const view = { bones: { visible: true, xray: true, style: 'octahedral' as const, selected: [], active: null } };
    h.render(view);
    const before = h.pixels();
    await h.loseContext();
    h.render(view);
    return { changed: h.changedPixels(before), total: before.length / 4, error: h.glError() };
  });
  expect(r.error).toBe(0);
  expect(r.changed / r.total).toBeLessThan(0.001);
});

test('follows devicePixelRatio and resizes: the silhouette and picking stay right in CSS pixels', async ({
  browser,
}) => {
  const hidpi = await browser.newPage({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 2 });
  try {
    await hidpi.goto(`http://localhost:${HARNESS_PORT}/renderer.html`);
    await hidpi.waitForFunction(() => document.title === 'renderer harness ready', null, { timeout: 90_000 });
    const r = await hidpi.evaluate(() => {
      const h = window.harness;
      h.loadBox();
      h.resizeCanvas(240, 160);
      h.setCamera({ yaw: 0, pitch: 0, target: [0, 1, 0], distance: 5 });
      const size = h.camera();
      const iou = h.silhouetteIoU('linear');
      const p = h.project([0.3, 0.9, 0.5]);
      return { size, iou, hit: h.pick(p.x, p.y) };
    });
    expect(r.size.bufferWidth).toBe(480);
    expect(r.size.bufferHeight).toBe(320);
    expect(r.iou.iou).toBeGreaterThanOrEqual(0.99);
    expect(r.hit!.point[0]).toBeCloseTo(0.3, 3);
    expect(r.hit!.point[1]).toBeCloseTo(0.9, 3);
  } finally {
    await hidpi.close();
  }
});
