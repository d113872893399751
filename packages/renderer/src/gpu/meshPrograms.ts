// Mesh program variants, compiled on first use and cached per context.
import * as twgl from 'twgl.js';
import { MESH_ATTRIBUTES, meshShaderSources, ShadeMode, SkinMode, type MeshVariant } from './meshShader';

/** Uses every attribute, so VAOs made with it bind all of a primitive's buffers. */
export const FULL_VARIANT: MeshVariant = {
  skin: SkinMode.Linear,
  influences: 8,
  morph: true,
  shade: ShadeMode.Lit,
  flat: false,
  texture: true,
};

export class MeshPrograms {
  private readonly cache = new Map<number, twgl.ProgramInfo>();

  constructor(private readonly gl: WebGL2RenderingContext) {}

  get(v: MeshVariant): twgl.ProgramInfo {
    const slots = v.influences === 1 ? 0 : v.influences === 2 ? 1 : v.influences === 4 ? 2 : 3;
    const key = v.skin | (slots << 2) | (+v.morph << 4) | (v.shade << 5) | (+v.flat << 8) | (+v.texture << 9);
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
