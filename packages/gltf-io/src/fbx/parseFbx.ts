// FBX into Bonework's model, loaded on demand (with three.js and its FBXLoader) in a chunk of its own: the
// file is checked (checkFbx), FBXLoader reads it, and its scene becomes a RigDocument by fbxScene.ts. What
// the loader would only log (console.warn / console.error) is kept as the result's warnings; what it throws
// is an FbxError naming the loader.
import { LoadingManager, Texture } from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import { checkFbx } from './checkFbx';
import { FbxError } from './fbxError';
import { documentOfFbxScene } from './fbxScene';
import type { FbxResult } from './readFbx';

export function parseFbx(bytes: Uint8Array, name: string): FbxResult {
  const layout = checkFbx(bytes);
  if (!layout.hasLimbNodes)
    throw new FbxError(
      'no-skeleton',
      'Objects',
      'the file has no skeleton (no LimbNode model): nothing to rig or animate',
    );
  const warnings: string[] = [];
  const loader = new FBXLoader(noTextures());
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  let scene: ReturnType<FBXLoader['parse']>;
  const { warn, error } = console;
  const keep = (...args: unknown[]) =>
    warnings.push(
      args
        .map(String)
        .join(' ')
        .replace(/^THREE\.FBXLoader:\s*/, ''),
    );
  console.warn = keep;
  console.error = keep;
  try {
    scene = loader.parse(buffer, '');
  } catch (e) {
    throw new FbxError('unreadable', 'FBXLoader', `three.js could not read the file: ${(e as Error).message}`);
  } finally {
    console.warn = warn;
    console.error = error;
  }
  const result = documentOfFbxScene(scene, layout.modelNames, name);
  return { ...result, warnings: [...warnings, ...result.warnings], format: layout.format, version: layout.version };
}

/** A loading manager whose every texture is a blank: images are not carried yet, and loading them needs a DOM. */
function noTextures(): LoadingManager {
  const manager = new LoadingManager();
  const blank = {
    path: '',
    setPath() {
      return this;
    },
    load: () => new Texture(),
  };
  manager.addHandler(/./, blank as never);
  return manager;
}
