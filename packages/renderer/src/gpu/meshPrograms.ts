// Mesh program variants, compiled on first use and cached per context.
import * as twgl from 'twgl.js';
import { MESH_ATTRIBUTES, meshShaderSources, ShadeMode, SkinMode, type MeshVariant } from './meshShader';

/** Uses every attribute, so VAOs made with it bind all of a primitive's buffers. */
export const FULL_VARIANT: MeshVariant = {
  skin: SkinMode.Linear,
  eight: true,
  morph: true,
  shade: ShadeMode.Lit,
  flat: false,
  texture: true,
};

export class MeshPrograms {
  private readonly cache = new Map<number, twgl.ProgramInfo>();

  constructor(private readonly gl: WebGL2RenderingContext) {}

  get(v: MeshVariant): twgl.ProgramInfo {
    const key = v.skin | (+v.eight << 2) | (+v.morph << 3) | (v.shade << 4) | (+v.flat << 7) | (+v.texture << 8);
    let program = this.cache.get(key);
    if (!program) {
      let log = '';
      program = twgl.createProgramInfo(
        this.gl,
        meshShaderSources(v),
        MESH_ATTRIBUTES,
        (message: string) => (log += message),
      );
      if (!program) throw new Error(`mesh shader variant ${JSON.stringify(v)} failed: ${log}`);
      this.cache.set(key, program);
    }
    return program;
  }

  dispose(): void {
    for (const p of this.cache.values()) this.gl.deleteProgram(p.program);
    this.cache.clear();
  }
}
