// Mesh program variants, compiled when first asked for (or prepared ahead, without waiting) and cached per context.
import type * as twgl from 'twgl.js';
import { MESH_ATTRIBUTES, meshShaderSources, type MeshVariant } from './meshShader';
import { LazyProgram } from './lazyProgram';

export class MeshPrograms {
  private readonly cache = new Map<number, LazyProgram>();

  constructor(private readonly gl: WebGL2RenderingContext) {}

  /** Starts compiling variant `v` (if it is not already), without waiting for it. */
  prepare(v: MeshVariant): LazyProgram {
    const slots = v.influences === 1 ? 0 : v.influences === 2 ? 1 : v.influences === 4 ? 2 : 3;
    const key = v.skin | (slots << 2) | (+v.morph << 4) | (v.shade << 5) | (+v.flat << 8) | (+v.texture << 9);
    let program = this.cache.get(key);
    if (!program) {
      program = new LazyProgram(
        this.gl,
        meshShaderSources(v),
        MESH_ATTRIBUTES,
        (log) => new Error(`mesh shader variant ${JSON.stringify(v)} failed: ${log}`),
      );
      this.cache.set(key, program);
    }
    return program;
  }

  /** Variant `v`, linked (waits for the driver the first time). */
  get(v: MeshVariant): twgl.ProgramInfo {
    return this.prepare(v).info;
  }

  dispose(): void {
    for (const p of this.cache.values()) p.dispose();
    this.cache.clear();
  }
}
