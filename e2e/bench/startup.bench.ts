// Editor startup: time from navigation to the first drawn frame of the Fox sample in headless Chromium
// (SwiftShader), and the gzip size of the built JavaScript. The peer is a minimal three.js glTF viewer
// (WebGLRenderer + GLTFLoader + AnimationMixer) bundled by the same Vite and loading the same Fox.glb.
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser } from '@playwright/test';
import { build } from 'vite';
import type { Benchmark } from '../../scripts/bench-types';

const root = resolve(import.meta.dirname, '../..');
// Our own build folder (BONEWORK_DIST, else a fresh temp folder), never the checkout's dist/: other test
// runs in the same checkout build there at the same time.
const dist = process.env.BONEWORK_DIST ?? join(tmpdir(), 'bonework-startup-dist-' + process.pid);
// Inside the repo's node_modules so that the peer's `three` import resolves; never committed. One folder
// per process, so that two bench runs do not rebuild each other's peer mid-measurement.
const peerDir = join(root, 'node_modules/.cache/bonework-startup-peer-' + process.pid);
const RUNS = 7;

const PEER_MAIN = `
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setSize(innerWidth, innerHeight);
document.body.style.margin = '0';
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x3b3b40);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2));
const camera = new THREE.PerspectiveCamera(45, innerWidth / innerHeight, 0.1, 10000);
new GLTFLoader().load('./Fox.glb', (gltf) => {
  scene.add(gltf.scene);
  const box = new THREE.Box3().setFromObject(gltf.scene);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3()).length();
  camera.position.copy(centre).add(new THREE.Vector3(size, size * 0.5, size));
  camera.lookAt(centre);
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  mixer.update(0);
  renderer.render(scene, camera);
  performance.mark('bonework:first-frame');
});
`;

function buildEditor(): void {
  const result = spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], {
    cwd: root,
    encoding: 'utf8',
    env: { ...process.env, BONEWORK_DIST: dist },
  });
  if (result.status !== 0) throw new Error(`vite build failed: ${result.stderr}`);
}

async function buildPeer(): Promise<void> {
  rmSync(peerDir, { recursive: true, force: true });
  mkdirSync(peerDir, { recursive: true });
  writeFileSync(
    join(peerDir, 'index.html'),
    '<!doctype html><html><body><script type="module" src="./main.js"></script></body></html>',
  );
  writeFileSync(join(peerDir, 'main.js'), PEER_MAIN);
  await build({
    root: peerDir,
    configFile: false,
    base: './',
    logLevel: 'silent',
    build: { outDir: join(peerDir, 'dist'), emptyOutDir: true },
  });
  copyFileSync(join(root, 'public/models/Fox.glb'), join(peerDir, 'dist/Fox.glb'));
}

const gzipBytes = (file: string) => gzipSync(readFileSync(file), { level: 9 }).length;

/** gzip -9 of every JS file of a build, what loads on demand included. */
function allJsGzipBytes(dir: string): number {
  const assets = join(dir, 'assets');
  return readdirSync(assets)
    .filter((f) => f.endsWith('.js'))
    .reduce((sum, f) => sum + gzipBytes(join(assets, f)), 0);
}
const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.glb': 'model/gltf-binary',
  '.md': 'text/markdown',
};

/** A plain static server: /app/… → dist, /peer/… → the peer build. */
function serve(): Promise<{ server: Server; origin: string }> {
  const roots: Record<string, string> = { app: dist, peer: join(peerDir, 'dist') };
  const server = createServer((req, res) => {
    const [, mount, ...rest] = decodeURIComponent((req.url ?? '/').split('?')[0]).split('/');
    const dir = roots[mount];
    const path = normalize(rest.join('/') || 'index.html');
    if (!dir || path.startsWith('..')) return void res.writeHead(404).end();
    try {
      const body = readFileSync(join(dir, path.endsWith('/') ? path + 'index.html' : path));
      res.writeHead(200, { 'Content-Type': TYPES[extname(path)] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  return new Promise((ok) =>
    server.listen(0, '127.0.0.1', () =>
      ok({ server, origin: `http://127.0.0.1:${(server.address() as { port: number }).port}` }),
    ),
  );
}

const launch = () =>
  chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });

/** Opens `url` in a fresh context (empty IndexedDB: the editor opens the sample) and waits for its first frame. */
async function loadToFirstFrame(browser: Browser, url: string, onScript?: (url: string) => void): Promise<number> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    if (onScript) context.on('request', (r) => void (r.url().split('?')[0].endsWith('.js') && onScript(r.url())));
    const page = await context.newPage();
    await page.goto(url);
    await page.waitForFunction(() => performance.getEntriesByName('bonework:first-frame').length > 0, null, {
      timeout: 60_000,
    });
    return await page.evaluate(() => performance.getEntriesByName('bonework:first-frame')[0].startTime);
  } finally {
    await context.close();
  }
}

/**
 * Navigation → first frame for each URL, median over fresh browser contexts. The URLs take turns run by
 * run, so that a change in machine load hits both alike.
 */
async function firstFrameMs(urls: readonly string[]): Promise<number[]> {
  const browser = await launch();
  try {
    const times: number[][] = urls.map(() => []);
    for (let i = 0; i < RUNS; i++) {
      for (const [k, url] of urls.entries()) times[k].push(await loadToFirstFrame(browser, url));
    }
    return times.map((t) => t.sort((a, b) => a - b)[Math.floor(t.length / 2)]);
  } finally {
    await browser.close();
  }
}

/** gzip -9 of the JS files the page requested from `dir` up to its first frame (what a user waits for). */
async function startupJsGzipBytes(browser: Browser, url: string, dir: string): Promise<number> {
  const scripts = new Set<string>();
  await loadToFirstFrame(browser, url, (script) => scripts.add(new URL(script).pathname.split('/').slice(2).join('/')));
  if (scripts.size === 0) throw new Error(`no JavaScript requested by ${url}`);
  return [...scripts].reduce((sum, file) => sum + gzipBytes(join(dir, file)), 0);
}

let prepared: Promise<void> | null = null;
const prepare = () =>
  (prepared ??= (async () => {
    // Only what this process made goes at exit: a BONEWORK_DIST given to us stays for the caller.
    process.once('exit', () => {
      rmSync(peerDir, { recursive: true, force: true });
      if (!process.env.BONEWORK_DIST) rmSync(dist, { recursive: true, force: true });
    });
    buildEditor();
    await buildPeer();
  })());

export const benchmarks: Benchmark[] = [
  {
    name: 'editor.startup.first-frame',
    async run() {
      await prepare();
      const { server, origin } = await serve();
      try {
        const [ours, peer] = await firstFrameMs([`${origin}/app/`, `${origin}/peer/`]);
        return {
          ours,
          peer,
          unit: 'ms',
          higherIsBetter: false,
          note: `navigation → first frame of Fox.glb, median of ${RUNS} interleaved runs, headless Chromium/SwiftShader; peer: three.js + GLTFLoader`,
        };
      } finally {
        server.close();
      }
    },
  },
  {
    name: 'editor.startup.js-gzip',
    async run() {
      await prepare();
      const { server, origin } = await serve();
      const browser = await launch();
      try {
        const ours = await startupJsGzipBytes(browser, `${origin}/app/`, dist);
        const peer = await startupJsGzipBytes(browser, `${origin}/peer/`, join(peerDir, 'dist'));
        return {
          ours: ours / 1024,
          peer: peer / 1024,
          unit: 'KiB',
          higherIsBetter: false,
          note: `gzip -9 of the JS requested up to the first frame (all built JS, on-demand chunks included: ${(allJsGzipBytes(dist) / 1024).toFixed(0)} KiB); peer: a minimal three.js glTF viewer built by the same Vite`,
        };
      } finally {
        await browser.close();
        server.close();
      }
    },
  },
];
