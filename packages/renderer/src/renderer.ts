// The viewport renderer: draws a RigDocument posed by a RigRuntime into a WebGL2 canvas.
import * as twgl from 'twgl.js';
import { mat3, mat4, vec3 } from 'gl-matrix';
import type { Primitive, RigDocument, Skeleton } from '@bonework/skeleton';
import { OrbitCamera } from './camera';
import { documentBounds } from './bounds';
import { placesMirrored } from './facing';
import { createBoneLayout, updateBoneSegments, type BoneLayout } from './boneLayout';
import { matricesToDualQuaternions } from './gpu/dualQuaternion';
import { DocumentGpu, type SyncCounts } from './gpu/documentGpu';
import { InstancedShape } from './gpu/boneGpu';
import { GizmoGpu } from './gpu/gizmoGpu';
import { GhostGpu } from './gpu/ghostGpu';
import { GhostBonesGpu } from './gpu/ghostBonesGpu';
import { MotionPathGpu } from './gpu/motionPathGpu';
import { layoutGizmo } from './gizmo/layout';
import { octahedron, sphere, stick } from './gpu/shapes';
import { MAX_MORPH_TARGETS, MESH_ATTRIBUTES, ShadeMode, SkinMode, type MeshVariant } from './gpu/meshShader';
import { MeshPrograms } from './gpu/meshPrograms';
import { LazyProgram } from './gpu/lazyProgram';
import { matricesToAffine } from './gpu/skinTexture';
import {
  boneFragmentShader,
  boneVertexShader,
  lineFragmentShader,
  lineVertexShader,
  pointFragmentShader,
  pointVertexShader,
} from './gpu/overlayShaders';
import { MeshPicker } from './picking/meshPicker';
import { createRay, distanceToSegment2d, projectToCanvas } from './picking/ray';
import type {
  GhostView,
  IkHandleView,
  MeshHit,
  MotionPathView,
  PickSides,
  RigRuntimeLike,
  ViewSkinningMethod,
  ViewState,
} from './types';

export interface RendererOptions {
  /** Keep the drawn frame readable after compositing (tests, screenshots). */
  readonly preserveDrawingBuffer?: boolean;
  /** Multisampled edges; on by default. */
  readonly antialias?: boolean;
}

export class RendererError extends Error {
  override readonly name = 'RendererError';
  constructor(
    readonly code: 'no-webgl2' | 'shader',
    message: string,
  ) {
    super(message);
  }
}

/** The programs of a context, compiling from the renderer's start (see LazyProgram); the point program on first use. */
interface Programs {
  readonly meshes: MeshPrograms;
  readonly line: LazyProgram;
  readonly bone: LazyProgram;
  point: LazyProgram | null;
}

/** What the first frame needs made, built then (it waits for the line and bone programs to link). */
interface Gpu {
  readonly meshes: MeshPrograms;
  readonly line: twgl.ProgramInfo;
  readonly bone: twgl.ProgramInfo;
  readonly grid: twgl.VertexArrayInfo;
  readonly gridVertexCount: number;
  readonly octahedra: InstancedShape;
  readonly sticks: InstancedShape;
  readonly spheres: InstancedShape;
  readonly gizmo: GizmoGpu;
  readonly ghosts: GhostGpu;
  /** Made when first drawn, with the point program. */
  ghostBones: GhostBonesGpu | null;
  motionPaths: MotionPathGpu | null;
  readonly white: WebGLTexture;
  readonly emptyJoints: WebGLTexture;
  readonly emptyMorphs: WebGLTexture;
}

const GRID_HALF_LINES = 10;
const BONE_COLOR = [0.62, 0.62, 0.66] as const;
/** The dark rim around every drawn bone and joint, in CSS pixels. */
const OUTLINE_PIXELS = 1.5;
const SELECTED_COLOR = [0.36, 0.62, 1.0] as const;
const ACTIVE_COLOR = [1.0, 0.72, 0.3] as const;
const IK_TIP_COLOR = [0.25, 0.9, 0.45] as const;
const VERTEX_MARK_COLOR = [1, 0.85, 0.1] as const;
const IK_PINNED_COLOR = [0.95, 0.25, 0.25] as const;
const IK_POLE_COLOR = [0.75, 0.45, 1.0] as const;
const BONE_PICK_PIXELS = 10;
/** Joint spheres are drawn on rigs of up to this many drawn bones; bigger ones show the bones alone. */
const JOINT_SPHERES_UP_TO = 5000;
const DEFAULT_BASE_COLOR = [0.8, 0.8, 0.8, 1];
const WIRE_COLOR = [0.05, 0.05, 0.06, 1];

export class Renderer {
  readonly camera = new OrbitCamera();
  readonly gl: WebGL2RenderingContext;
  private programs: Programs | null = null;
  private gpu: Gpu | null = null;
  private doc: RigDocument | null = null;
  private docGpu: DocumentGpu | null = null;
  private imagesReady: Promise<void> = Promise.resolve();
  /** What the scene radius was computed from: vertex arrays, and the skeleton where a rigid mesh hangs. */
  private boundsKey: { positions: Float32Array[]; skeleton: Skeleton | null } | null = null;
  private boneLayout: BoneLayout | null = null;
  private picker: MeshPicker | null = null;
  private nodeIndex = new Map<string, number>();
  private sceneRadius = 1;
  private gridSpacing = 1;
  private contextLost = false;
  private selectedSource: readonly string[] | null = null;
  private selected = new Set<string>();
  private readonly ray = createRay();
  private readonly scratchModel = new Float32Array(16);
  private readonly scratchNormal = mat3.create();
  private readonly scratchBone = new Float32Array(16);
  private readonly scratchVec = vec3.create();
  private readonly scratch2d = new Float64Array(4);
  private readonly meshUniforms: Record<string, unknown> = {
    u_morphWeights: new Float32Array(MAX_MORPH_TARGETS),
  };
  private readonly boneUniforms = {
    u_viewProjection: this.camera.viewProjection,
    u_viewDir: vec3.create(),
    u_alpha: 1,
    u_outline: 0,
    u_pixel: new Float32Array(2),
    u_centre: new Float32Array(3),
  };
  private readonly listeners: [string, EventListener][] = [];
  /** The shader variant of the primitive being drawn (reused, no allocation per draw). */
  private readonly variant: { -readonly [K in keyof MeshVariant]: MeshVariant[K] } = {
    skin: SkinMode.None,
    influences: 1,
    morph: false,
    shade: ShadeMode.Lit,
    flat: false,
    texture: false,
  };
  /** Skinning method per instance of the last frame, so picking hits the surface that was drawn. */
  private drawnMethods: ('linear' | 'dualQuaternion')[] = [];
  /** Per instance of the ghosts being drawn: dual quaternions (reused, no allocation per frame). */
  private readonly ghostDq: boolean[] = [];
  private readonly ghostColor = new Float32Array(4);

  constructor(
    readonly canvas: HTMLCanvasElement,
    options: RendererOptions = {},
  ) {
    const gl = canvas.getContext('webgl2', {
      preserveDrawingBuffer: options.preserveDrawingBuffer ?? false,
      antialias: options.antialias ?? true,
      premultipliedAlpha: false,
      alpha: false,
    });
    if (!gl) throw new RendererError('no-webgl2', 'WebGL2 is not available in this browser');
    this.gl = gl;
    const lost = (event: Event) => {
      event.preventDefault(); // allows the browser to restore the context
      this.contextLost = true;
      this.programs = null;
      this.gpu = null;
    };
    const restored = () => {
      this.contextLost = false;
      this.programs = this.startPrograms();
      // The GL objects are gone, the decoded images are not: upload again from them.
      if (this.doc && this.docGpu) {
        this.docGpu.restore(this.doc, this.nodeIndex);
        this.prepareDocumentPrograms(this.docGpu);
      }
    };
    this.listen('webglcontextlost', lost);
    this.listen('webglcontextrestored', restored);
    this.programs = this.startPrograms();
    this.resize();
  }

  private listen(type: string, listener: EventListener): void {
    this.canvas.addEventListener(type, listener);
    this.listeners.push([type, listener]);
  }

  /**
   * Starts compiling what every frame draws with (the grid's lines, the bones), without waiting: the renderer is
   * made before the document arrives, and the driver compiles while it loads. The mesh variants start once the
   * document says which (prepareDocumentPrograms); the point program when ghosts or paths first need it.
   */
  private startPrograms(): Programs {
    const gl = this.gl;
    // Where present, this lets the driver compile on threads of its own (enabling it is enough).
    gl.getExtension('KHR_parallel_shader_compile');
    const failure = (log: string) => new RendererError('shader', `shader failed to compile: ${log}`);
    return {
      meshes: new MeshPrograms(gl),
      line: new LazyProgram(gl, [lineVertexShader, lineFragmentShader], [], failure),
      bone: new LazyProgram(gl, [boneVertexShader, boneFragmentShader], [], failure),
      point: null,
    };
  }

  private pointProgram(programs: Programs): twgl.ProgramInfo {
    const failure = (log: string) => new RendererError('shader', `shader failed to compile: ${log}`);
    programs.point ??= new LazyProgram(this.gl, [pointVertexShader, pointFragmentShader], [], failure);
    return programs.point.info;
  }

  /** The mesh variants `docGpu`'s primitives draw with in the default view, started without waiting. */
  private prepareDocumentPrograms(docGpu: DocumentGpu): void {
    const programs = this.programs;
    const doc = this.doc;
    if (!programs || !doc) return;
    doc.meshes.forEach((mesh, m) =>
      mesh.primitives.forEach((primitive, p) => {
        const prim = docGpu.primitives[m]?.[p];
        if (!prim) return;
        const material = primitive.material >= 0 ? doc.materials[primitive.material] : undefined;
        programs.meshes.prepare({
          skin: prim.influences ? SkinMode.Linear : SkinMode.None,
          influences: prim.influences ? prim.usedInfluences : 1,
          morph: prim.morphCount > 0,
          shade: ShadeMode.Lit,
          flat: !primitive.normals,
          texture: !!material && material.baseColorTexture >= 0,
        });
      }),
    );
  }

  /** The GPU objects every frame uses, made on the first frame (null while the context is lost). */
  private readyGpu(): Gpu | null {
    if (this.contextLost || !this.programs || this.gl.isContextLost()) return null;
    this.gpu ??= this.createGpu(this.programs);
    return this.gpu;
  }

  private createGpu(programs: Programs): Gpu {
    const gl = this.gl;
    const line = programs.line.info;
    const bone = programs.bone.info;
    const grid = gridLines();
    const gridInfo = twgl.createBufferInfoFromArrays(gl, {
      a_position: { numComponents: 3, data: grid.positions },
      a_color: { numComponents: 4, data: grid.colors },
    });
    const floatTexture = (target: number) => {
      const texture = gl.createTexture();
      gl.bindTexture(target, texture);
      if (target === gl.TEXTURE_2D) gl.texStorage2D(target, 1, gl.RGBA32F, 1, 1);
      else gl.texStorage3D(target, 1, gl.RGBA32F, 1, 1, 2);
      gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      return texture;
    };
    const gpu: Gpu = {
      meshes: programs.meshes,
      line,
      bone,
      grid: twgl.createVertexArrayInfo(gl, line, gridInfo),
      gridVertexCount: grid.positions.length / 3,
      octahedra: new InstancedShape(gl, bone, octahedron(), 64),
      sticks: new InstancedShape(gl, bone, stick(), 64),
      spheres: new InstancedShape(gl, bone, sphere(2), 128),
      gizmo: new GizmoGpu(gl, line),
      ghosts: new GhostGpu(gl),
      ghostBones: null,
      motionPaths: null,
      white: whiteTexture(gl),
      emptyJoints: floatTexture(gl.TEXTURE_2D),
      emptyMorphs: floatTexture(gl.TEXTURE_2D_ARRAY),
    };
    // Attributes a primitive lacks read these constants (context state, not VAO state); every variant
    // binds the same locations.
    const attrib = (name: string) => MESH_ATTRIBUTES.indexOf(name);
    for (const name of ['a_joints0', 'a_joints1']) {
      const loc = attrib(name);
      if (loc >= 0) gl.vertexAttribI4ui(loc, 0, 0, 0, 0);
    }
    for (const name of ['a_weights0', 'a_weights1', 'a_normal']) {
      const loc = attrib(name);
      if (loc >= 0) gl.vertexAttrib4f(loc, 0, 0, 0, 0);
    }
    const uv = attrib('a_uv');
    if (uv >= 0) gl.vertexAttrib4f(uv, 0, 0, 0, 0);
    return gpu;
  }

  /**
   * Shows `doc`. Derived state follows identity, as export does: what `doc` shares with the previous
   * document (primitives, skins, images, vertex arrays) keeps its GPU copy, BVHs and bounds, so a rename
   * uploads nothing and a joint move in Edit mode only the skeleton's matrices (as every frame does).
   */
  setDocument(doc: RigDocument): void {
    const previous = this.doc;
    if (doc === previous) return;
    this.doc = doc;
    this.nodeIndex = new Map(doc.skeleton.bones.map((b, i) => [b.name, i]));
    this.boneLayout = createBoneLayout(doc);
    if (this.picker && previous && sameStructure(previous, doc)) this.picker.setDocument(doc);
    else this.picker = new MeshPicker(doc);
    this.drawnMethods = doc.instances.map(() => 'linear');
    this.updateSceneRadius(doc);
    if (this.programs && !this.contextLost) {
      this.docGpu ??= new DocumentGpu(this.gl);
      this.imagesReady = this.docGpu.sync(doc, this.nodeIndex);
      this.prepareDocumentPrograms(this.docGpu);
    }
  }

  private updateSceneRadius(doc: RigDocument): void {
    const positions = doc.instances.flatMap(
      (instance) => doc.meshes[instance.mesh]?.primitives.map((p) => p.positions) ?? [],
    );
    const rigid = doc.instances.some((instance) => instance.skin < 0);
    const key = { positions, skeleton: rigid ? doc.skeleton : null };
    const old = this.boundsKey;
    if (
      old &&
      old.skeleton === key.skeleton &&
      old.positions.length === positions.length &&
      old.positions.every((p, i) => p === positions[i])
    )
      return;
    this.boundsKey = key;
    const bounds = documentBounds(doc);
    this.sceneRadius = Math.max(
      1e-3,
      0.5 * Math.hypot(bounds.max[0] - bounds.min[0], bounds.max[1] - bounds.min[1], bounds.max[2] - bounds.min[2]),
    );
    // Grid lines at a power of ten, about a fifth of the model's size apart.
    this.gridSpacing = Math.pow(10, Math.round(Math.log10(this.sceneRadius / 2.5)));
  }

  /** Resolves when every image of the current document is decoded and uploaded. */
  whenReady(): Promise<void> {
    return this.imagesReady;
  }

  /** How many primitives, skins and images the GPU copy has (re)made since the renderer was created. */
  uploadCounts(): Readonly<SyncCounts> {
    return { ...(this.docGpu?.counts ?? { primitivesUploaded: 0, skinsReuploaded: 0, imagesDecoded: 0 }) };
  }

  /**
   * Re-uploads the skin weights of vertices [firstVertex, firstVertex + vertexCount) after painting.
   * Weights edited in place are read from the retained document. When the edit produced a new document
   * instead (new weight arrays, same meshes and primitives; @bonework/skeleton treats skin arrays as
   * immutable and caches them by identity), pass it as `document`: it becomes the retained document.
   */
  updateSkinWeights(
    meshIndex: number,
    primitiveIndex: number,
    firstVertex = 0,
    vertexCount?: number,
    document?: RigDocument,
  ): void {
    if (document && this.doc && document !== this.doc) {
      this.doc = document;
      this.picker?.setDocument(document);
    }
    const primitive: Primitive | undefined = this.doc?.meshes[meshIndex]?.primitives[primitiveIndex];
    // The picking BVH stays: weights alone do not move the surface of the pose it was built for (a paint
    // stroke paints on the pose at its start); the next pose or runtime change re-skins with the new weights.
    if (!primitive || !this.docGpu) return;
    const count = vertexCount ?? primitive.vertexCount - firstVertex;
    this.docGpu.updateSkinWeights(meshIndex, primitiveIndex, primitive, firstVertex, count, this.doc!);
  }

  /** Matches the drawing buffer to the canvas's CSS size × devicePixelRatio. */
  resize(): void {
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    const width = Math.max(1, Math.round((this.canvas.clientWidth || this.canvas.width / dpr) * dpr));
    const height = Math.max(1, Math.round((this.canvas.clientHeight || this.canvas.height / dpr) * dpr));
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
    this.syncAspect();
  }

  private syncAspect(): void {
    const aspect = this.gl.drawingBufferWidth / Math.max(1, this.gl.drawingBufferHeight);
    if (aspect !== this.camera.aspect) {
      this.camera.aspect = aspect;
      this.camera.update();
    }
  }

  private method(view: ViewState, mesh: number): ViewSkinningMethod {
    return typeof view.skinning === 'string' ? view.skinning : (view.skinning[mesh] ?? 'linear');
  }

  /** Draws one frame of `runtime`'s current pose. */
  render(runtime: RigRuntimeLike, view: ViewState): void {
    const gpu = this.readyGpu();
    if (!gpu) return;
    const gl = this.gl;
    this.syncAspect();
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    const silhouette = view.silhouette ?? false;
    const bg = silhouette ? [0, 0, 0, 1] : (view.background ?? [0.23, 0.23, 0.25, 1]);
    gl.clearColor(bg[0], bg[1], bg[2], bg[3]);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.BLEND);

    if (view.grid && !silhouette) this.drawGrid(gpu);
    if (this.doc && this.docGpu) this.drawMeshes(gpu, this.doc, this.docGpu, runtime, view, silhouette);
    const ghosts = !silhouette && view.onionSkin ? view.onionSkin.ghosts : [];
    if (view.onionSkin?.bonesOnly) {
      if (this.boneLayout && ghosts.length) this.drawGhostBones(gpu, this.boneLayout, ghosts);
    } else if (this.doc && this.docGpu && ghosts.length) {
      this.drawGhosts(gpu, this.doc, this.docGpu, ghosts, view);
    }
    gpu.ghosts.trim(view.onionSkin?.bonesOnly ? 0 : ghosts.length);
    if (view.bones.visible && !silhouette && this.boneLayout) this.drawBones(gpu, runtime, view);
    if (view.motionPaths?.length && !silhouette) this.drawMotionPaths(gpu, view.motionPaths);
    if (view.ikHandles?.length && !silhouette) this.drawIkHandles(gpu, view.ikHandles);
    if (view.vertexMarks?.length && !silhouette) this.drawVertexMarks(gpu, view.vertexMarks);
    const [width, height] = this.cssSize();
    const gizmo = view.gizmo && !silhouette && layoutGizmo(view.gizmo, { ...this.camera, width, height });
    if (gizmo) gpu.gizmo.draw(gizmo, this.camera.viewProjection, mat4.identity(this.scratchModel));
    gl.bindVertexArray(null);
  }

  private drawGrid(gpu: Gpu): void {
    const gl = this.gl;
    gl.useProgram(gpu.line.program);
    const s = this.gridSpacing;
    mat4.fromScaling(this.scratchModel, [s, s, s]);
    twgl.setUniforms(gpu.line, { u_viewProjection: this.camera.viewProjection, u_model: this.scratchModel });
    gl.bindVertexArray(gpu.grid.vertexArrayObject!);
    gl.drawArrays(gl.LINES, 0, gpu.gridVertexCount);
  }

  private drawMeshes(
    gpu: Gpu,
    doc: RigDocument,
    docGpu: DocumentGpu,
    runtime: RigRuntimeLike,
    view: ViewState,
    silhouette: boolean,
  ): void {
    const gl = this.gl;
    const world = runtime.pose.world;
    const u = this.meshUniforms;
    const morphWeights = u.u_morphWeights as Float32Array;
    u.u_viewProjection = this.camera.viewProjection;
    u.u_eye = this.camera.eye;
    u.u_wireColor = WIRE_COLOR;
    const wire = view.wireframe && !silhouette;
    if (wire) {
      // Push filled faces back a little so the edges drawn over them win the depth test.
      gl.enable(gl.POLYGON_OFFSET_FILL);
      gl.polygonOffset(1, 1);
    }
    for (let i = 0; i < doc.instances.length; i++) {
      const instance = doc.instances[i];
      const inst = docGpu.instances[i];
      const mesh = doc.meshes[instance.mesh];
      if (!mesh) continue;
      const node = inst.node;
      if (node >= 0) this.scratchModel.set(world.subarray(16 * node, 16 * node + 16));
      else mat4.identity(this.scratchModel);
      mat3.normalFromMat4(this.scratchNormal, this.scratchModel);
      u.u_model = this.scratchModel;
      u.u_normalMatrix = this.scratchNormal;

      let skinMode = SkinMode.None;
      let matrices: Float32Array | null = null;
      u.u_joints = gpu.emptyJoints;
      if (inst.matrices && inst.dualQuaternions && runtime.skinMatrices) {
        matrices = runtime.skinMatrices(i);
        const dq = this.method(view, instance.mesh) === 'dual-quaternion';
        this.drawnMethods[i] = dq ? 'dualQuaternion' : 'linear';
        if (dq) {
          matricesToDualQuaternions(matrices, inst.jointCount, inst.dqScratch);
          inst.dualQuaternions.upload(inst.dqScratch);
          u.u_joints = inst.dualQuaternions.texture;
          skinMode = SkinMode.DualQuaternion;
        } else {
          matricesToAffine(matrices, inst.jointCount, inst.affineScratch);
          inst.matrices.upload(inst.affineScratch);
          u.u_joints = inst.matrices.texture;
          skinMode = SkinMode.Linear;
        }
      }
      // glTF: a mirroring transform (negative determinant) turns the front faces clockwise.
      gl.frontFace(placesMirrored(this.scratchModel, matrices) ? gl.CW : gl.CCW);
      const weights = view.weights;
      u.u_weightJoint = weights.mode === 'bone' ? (inst.jointIndex.get(weights.bone) ?? -1) : -1;
      // A rigid mesh moves with its node alone: all its weight is on that bone.
      u.u_rigidWeight = weights.mode === 'bone' && node >= 0 && doc.skeleton.bones[node].name === weights.bone ? 1 : 0;
      const mode = silhouette
        ? ShadeMode.Silhouette
        : weights.mode === 'bone'
          ? ShadeMode.WeightHeat
          : weights.mode === 'all' && skinMode !== SkinMode.None
            ? ShadeMode.WeightAll
            : ShadeMode.Lit;

      // Morph weights: the pose's for this node, else the instance's, else the mesh defaults.
      const posed = node >= 0 ? runtime.pose.morphWeights.get(node) : undefined;
      const fallback = instance.morphWeights ?? mesh.morphWeights;
      morphWeights.fill(0);
      const source = posed ?? fallback;
      for (let t = 0; t < Math.min(MAX_MORPH_TARGETS, source.length); t++) morphWeights[t] = source[t];

      for (let p = 0; p < mesh.primitives.length; p++) {
        const primitive = mesh.primitives[p];
        const prim = docGpu.primitives[instance.mesh][p];
        const material = primitive.material >= 0 ? doc.materials[primitive.material] : undefined;
        const texture = material && material.baseColorTexture >= 0 ? docGpu.textures[material.baseColorTexture] : null;
        // glTF: back faces are culled unless the material is double-sided (the default material is not).
        if (material?.doubleSided) gl.disable(gl.CULL_FACE);
        else gl.enable(gl.CULL_FACE);
        const variant = this.variant;
        variant.skin = prim.influences ? skinMode : SkinMode.None;
        variant.influences = prim.influences ? prim.usedInfluences : 1;
        variant.morph = prim.morphCount > 0;
        variant.shade = !prim.influences && mode === ShadeMode.WeightAll ? ShadeMode.Lit : mode;
        variant.flat = view.flatShading || !primitive.normals;
        variant.texture = !!texture && variant.shade === ShadeMode.Lit;
        u.u_morphCount = Math.min(MAX_MORPH_TARGETS, prim.morphCount);
        u.u_morphs = prim.morphTexture ?? gpu.emptyMorphs;
        u.u_baseColor = material ? material.baseColorFactor : DEFAULT_BASE_COLOR;
        u.u_baseTexture = texture ?? gpu.white;
        const program = gpu.meshes.get(variant);
        gl.useProgram(program.program);
        twgl.setUniforms(program, u);
        gl.bindVertexArray(prim.triangles.vertexArrayObject!);
        twgl.drawBufferInfo(gl, prim.triangles, gl.TRIANGLES);
        if (wire) {
          variant.shade = ShadeMode.Wire;
          const wireProgram = gpu.meshes.get(variant);
          gl.useProgram(wireProgram.program);
          twgl.setUniforms(wireProgram, u);
          gl.bindVertexArray(prim.edges.vertexArrayObject!);
          twgl.drawBufferInfo(gl, prim.edges, gl.LINES);
        }
      }
    }
    gl.disable(gl.POLYGON_OFFSET_FILL);
    gl.disable(gl.CULL_FACE);
    gl.frontFace(gl.CCW);
  }

  private boneColor(name: string, active: string | null): readonly [number, number, number] {
    if (name === active) return ACTIVE_COLOR;
    return this.selected.has(name) ? SELECTED_COLOR : BONE_COLOR;
  }

  private drawBones(gpu: Gpu, runtime: RigRuntimeLike, view: ViewState): void {
    const gl = this.gl;
    const layout = this.boneLayout!;
    const bones = this.doc!.skeleton.bones;
    if (view.bones.selected !== this.selectedSource) {
      this.selectedSource = view.bones.selected;
      this.selected = new Set(view.bones.selected);
    }
    const world = runtime.pose.world;
    updateBoneSegments(layout, world, this.sceneRadius * 0.1);
    const shapes = view.bones.style === 'stick' ? gpu.sticks : gpu.octahedra;
    const size = view.bones.size ?? 1;
    const m = this.scratchBone;
    const x = this.scratchVec;
    let sphereCount = 0;
    const { heads, tails } = layout;
    for (let s = 0; s < layout.bones.length; s++) {
      const b = layout.bones[s];
      const hx = heads[3 * s],
        hy = heads[3 * s + 1],
        hz = heads[3 * s + 2];
      const dx = tails[3 * s] - hx,
        dy = tails[3 * s + 1] - hy,
        dz = tails[3 * s + 2] - hz;
      const length = Math.hypot(dx, dy, dz) || 1e-6;
      const ux = dx / length,
        uy = dy / length,
        uz = dz / length;
      // Side axis: the bone's own X (its roll), made perpendicular to the head→tail direction.
      const w = 16 * b;
      vec3.set(x, world[w], world[w + 1], world[w + 2]);
      let d = x[0] * ux + x[1] * uy + x[2] * uz;
      vec3.set(x, x[0] - d * ux, x[1] - d * uy, x[2] - d * uz);
      if (vec3.length(x) < 1e-6) {
        // The bone points along its own X: take world X (or Y when nearly parallel) instead.
        const useX = Math.abs(ux) < 0.9;
        d = useX ? ux : uy;
        vec3.set(x, (useX ? 1 : 0) - d * ux, (useX ? 0 : 1) - d * uy, -d * uz);
      }
      vec3.normalize(x, x);
      const zx = x[1] * uz - x[2] * uy,
        zy = x[2] * ux - x[0] * uz,
        zz = x[0] * uy - x[1] * ux;
      // The width follows the length (times the view's bone size); the length goes head to tail.
      const width = length * size;
      m[0] = x[0] * width;
      m[1] = x[1] * width;
      m[2] = x[2] * width;
      m[3] = 0;
      m[4] = dx;
      m[5] = dy;
      m[6] = dz;
      m[7] = 0;
      m[8] = zx * width;
      m[9] = zy * width;
      m[10] = zz * width;
      m[11] = 0;
      m[12] = hx;
      m[13] = hy;
      m[14] = hz;
      m[15] = 1;
      const [r, g, bl] = this.boneColor(bones[b].name, view.bones.active);
      shapes.set(s, m, r, g, bl, 1);
      // Joint spheres at the head, and at the tail of bones without a drawn child (not for huge rigs: 128
      // triangles each, 200k of them held a software-rendered page for seconds a frame).
      const radius = 0.07 * width;
      const ends = layout.bones.length > JOINT_SPHERES_UP_TO ? 0 : layout.tailChild[s] === -1 ? 2 : 1;
      for (let end = 0; end < ends; end++) {
        m.fill(0);
        m[0] = m[5] = m[10] = radius;
        m[15] = 1;
        m[12] = end ? tails[3 * s] : hx;
        m[13] = end ? tails[3 * s + 1] : hy;
        m[14] = end ? tails[3 * s + 2] : hz;
        gpu.spheres.set(sphereCount++, m, r, g, bl, 1);
      }
    }
    if (view.bones.xray) {
      // Bones over the mesh: forget the mesh depth, and let the mesh show through a little.
      gl.clear(gl.DEPTH_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    }
    gl.useProgram(gpu.bone.program);
    const v = this.camera.view;
    const bu = this.boneUniforms;
    bu.u_viewProjection = this.camera.viewProjection;
    vec3.set(bu.u_viewDir, v[2], v[6], v[10]);
    bu.u_alpha = view.bones.xray ? 0.7 : 1;
    bu.u_outline = 0;
    twgl.setUniforms(gpu.bone, bu);
    shapes.draw(layout.bones.length);
    gpu.spheres.draw(sphereCount);
    // Then a dark rim, so that bones show on grey and white meshes too: each shape again, grown a little on
    // screen and pushed back in depth, so it is seen only around the bones drawn above (on their neighbours too).
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    bu.u_outline = OUTLINE_PIXELS * dpr;
    bu.u_pixel[0] = 2 / Math.max(1, gl.drawingBufferWidth);
    bu.u_pixel[1] = 2 / Math.max(1, gl.drawingBufferHeight);
    gl.enable(gl.POLYGON_OFFSET_FILL);
    gl.polygonOffset(2, 8);
    bu.u_centre.set(view.bones.style === 'stick' ? [0, 0.5, 0] : [0, 0.3, 0]);
    twgl.setUniforms(gpu.bone, bu);
    shapes.draw(layout.bones.length);
    bu.u_centre.fill(0);
    twgl.setUniforms(gpu.bone, bu);
    gpu.spheres.draw(sphereCount);
    gl.disable(gl.POLYGON_OFFSET_FILL);
    gl.disable(gl.BLEND);
  }

  /** Bones-only onion skin: each ghost's bones as tinted lines and joint dots, over the model like x-ray bones. */
  private drawGhostBones(gpu: Gpu, layout: BoneLayout, ghosts: readonly GhostView[]): void {
    const gl = this.gl;
    gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    const model = mat4.identity(this.scratchModel) as Float32Array;
    gpu.ghostBones ??= new GhostBonesGpu(gl, gpu.line, this.pointProgram(this.programs!));
    gpu.ghostBones.draw(layout, ghosts, this.sceneRadius * 0.1, this.camera.viewProjection, model, dpr);
    gl.disable(gl.BLEND);
    gl.enable(gl.DEPTH_TEST);
  }

  /**
   * Onion-skin ghosts of the meshes: each ghost's own joint texture (GhostGpu) read by the same skinning
   * shader variants as the model, shaded in one tint and blended, not writing depth.
   */
  private drawGhosts(
    gpu: Gpu,
    doc: RigDocument,
    docGpu: DocumentGpu,
    ghosts: readonly GhostView[],
    view: ViewState,
  ): void {
    const gl = this.gl;
    const u = this.meshUniforms;
    const morphWeights = u.u_morphWeights as Float32Array;
    const dq = this.ghostDq;
    dq.length = doc.instances.length;
    for (let i = 0; i < doc.instances.length; i++)
      dq[i] = this.method(view, doc.instances[i].mesh) === 'dual-quaternion';
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.depthMask(false);
    // A ghost where the model already is (the parts that do not move) stays behind it: only what moved shows.
    gl.depthFunc(gl.LESS);
    gl.enable(gl.POLYGON_OFFSET_FILL);
    gl.polygonOffset(1, 4);
    u.u_viewProjection = this.camera.viewProjection;
    u.u_eye = this.camera.eye;
    u.u_weightJoint = -1;
    u.u_rigidWeight = 0;
    const color = this.ghostColor;
    ghosts.forEach((ghost, g) => {
      const textures = gpu.ghosts.prepare(g, ghost, docGpu.instances, dq);
      color[0] = ghost.color[0];
      color[1] = ghost.color[1];
      color[2] = ghost.color[2];
      color[3] = ghost.opacity;
      u.u_ghostColor = color;
      for (let i = 0; i < doc.instances.length; i++) {
        const instance = doc.instances[i];
        const inst = docGpu.instances[i];
        const mesh = doc.meshes[instance.mesh];
        if (!mesh || !inst) continue;
        const node = inst.node;
        if (node >= 0) this.scratchModel.set(ghost.world.subarray(16 * node, 16 * node + 16));
        else mat4.identity(this.scratchModel);
        mat3.normalFromMat4(this.scratchNormal, this.scratchModel);
        const skin = ghost.skinMatrices[i];
        gl.frontFace(placesMirrored(this.scratchModel, skin?.length ? skin : null) ? gl.CW : gl.CCW);
        u.u_model = this.scratchModel;
        u.u_normalMatrix = this.scratchNormal;
        const texture = textures[i];
        u.u_joints = texture ? texture.texture : gpu.emptyJoints;
        const skinMode = texture ? (dq[i] ? SkinMode.DualQuaternion : SkinMode.Linear) : SkinMode.None;
        const source =
          (node >= 0 ? ghost.morphWeights.get(node) : undefined) ?? instance.morphWeights ?? mesh.morphWeights;
        morphWeights.fill(0);
        for (let t = 0; t < Math.min(MAX_MORPH_TARGETS, source.length); t++) morphWeights[t] = source[t];
        for (let p = 0; p < mesh.primitives.length; p++) {
          const primitive = mesh.primitives[p];
          const prim = docGpu.primitives[instance.mesh][p];
          const material = primitive.material >= 0 ? doc.materials[primitive.material] : undefined;
          if (material?.doubleSided) gl.disable(gl.CULL_FACE);
          else gl.enable(gl.CULL_FACE);
          const variant = this.variant;
          variant.skin = prim.influences ? skinMode : SkinMode.None;
          variant.influences = prim.influences ? prim.usedInfluences : 1;
          variant.morph = prim.morphCount > 0;
          variant.shade = ShadeMode.Ghost;
          variant.flat = view.flatShading || !primitive.normals;
          variant.texture = false;
          u.u_morphCount = Math.min(MAX_MORPH_TARGETS, prim.morphCount);
          u.u_morphs = prim.morphTexture ?? gpu.emptyMorphs;
          u.u_baseTexture = gpu.white;
          const program = gpu.meshes.get(variant);
          gl.useProgram(program.program);
          twgl.setUniforms(program, u);
          gl.bindVertexArray(prim.triangles.vertexArrayObject!);
          twgl.drawBufferInfo(gl, prim.triangles, gl.TRIANGLES);
        }
      }
    });
    gl.depthMask(true);
    gl.depthFunc(gl.LEQUAL);
    gl.disable(gl.POLYGON_OFFSET_FILL);
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE);
    gl.frontFace(gl.CCW);
  }

  /** Motion paths over the model and bones (not hidden by them: a path is read whole, as in Blender's x-ray). */
  private drawMotionPaths(gpu: Gpu, paths: readonly MotionPathView[]): void {
    const gl = this.gl;
    gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    gpu.motionPaths ??= new MotionPathGpu(gl, gpu.line, this.pointProgram(this.programs!));
    gpu.motionPaths.draw(paths, this.camera.viewProjection, mat4.identity(this.scratchModel), dpr);
    gl.disable(gl.BLEND);
    gl.enable(gl.DEPTH_TEST);
  }

  /** The weight slots the skinning shader reads, per mesh and primitive (0: not skinned), for tests. */
  shaderInfluences(): number[][] {
    return (this.docGpu?.primitives ?? []).map((mesh) => mesh.map((p) => (p.influences ? p.usedInfluences : 0)));
  }

  /** How many ghost joint textures were uploaded since the renderer was created (re-sampling costs, for tests). */
  ghostUploads(): number {
    return this.gpu?.ghosts.uploads ?? 0;
  }

  /** IK handles over everything (depth cleared): tips green (pinned: red), poles violet and smaller. */
  private drawIkHandles(gpu: Gpu, handles: readonly IkHandleView[]): void {
    const m = this.scratchBone;
    handles.forEach((h, i) => {
      const radius = (h.kind === 'pole' ? 0.014 : 0.02) * this.sceneRadius;
      m.fill(0);
      m[0] = m[5] = m[10] = radius;
      m[12] = h.position[0];
      m[13] = h.position[1];
      m[14] = h.position[2];
      m[15] = 1;
      const [r, g, b] = h.kind === 'pole' ? IK_POLE_COLOR : h.pinned ? IK_PINNED_COLOR : IK_TIP_COLOR;
      gpu.spheres.set(i, m, r, g, b, 1);
    });
    this.drawSpheresOnTop(gpu, handles.length);
  }

  /** The first `count` instanced spheres as set, over everything drawn so far (depth cleared). */
  private drawSpheresOnTop(gpu: Gpu, count: number): void {
    const gl = this.gl;
    gl.clear(gl.DEPTH_BUFFER_BIT);
    gl.useProgram(gpu.bone.program);
    const v = this.camera.view;
    const bu = this.boneUniforms;
    bu.u_viewProjection = this.camera.viewProjection;
    vec3.set(bu.u_viewDir, v[2], v[6], v[10]);
    bu.u_alpha = 1;
    bu.u_outline = 0; // the bones' rim pass leaves it set
    twgl.setUniforms(gpu.bone, bu);
    gpu.spheres.draw(count);
  }

  /** Vertex marks over everything (depth cleared): small yellow dots, so a selection shows through the mesh. */
  private drawVertexMarks(gpu: Gpu, marks: Float32Array): void {
    const m = this.scratchBone;
    const radius = 0.006 * this.sceneRadius;
    const count = Math.floor(marks.length / 3);
    for (let i = 0; i < count; i++) {
      m.fill(0);
      m[0] = m[5] = m[10] = radius;
      m[12] = marks[3 * i];
      m[13] = marks[3 * i + 1];
      m[14] = marks[3 * i + 2];
      m[15] = 1;
      gpu.spheres.set(i, m, VERTEX_MARK_COLOR[0], VERTEX_MARK_COLOR[1], VERTEX_MARK_COLOR[2], 1);
    }
    this.drawSpheresOnTop(gpu, count);
  }

  /**
   * Frames the named bones (head to tail, as drawn) in the current pose: the editor's frame-selected.
   * Returns false (camera unchanged) when none of them is drawn.
   */
  frameBones(names: readonly string[], runtime: RigRuntimeLike, pad = 0): boolean {
    const layout = this.boneLayout;
    if (!layout || !this.doc) return false;
    updateBoneSegments(layout, runtime.pose.world, this.sceneRadius * 0.1);
    const wanted = new Set(names);
    const min = [Infinity, Infinity, Infinity],
      max = [-Infinity, -Infinity, -Infinity];
    layout.bones.forEach((b, s) => {
      if (!wanted.has(this.doc!.skeleton.bones[b].name)) return;
      for (const points of [layout.heads, layout.tails]) {
        for (let k = 0; k < 3; k++) {
          min[k] = Math.min(min[k], points[3 * s + k]);
          max[k] = Math.max(max[k], points[3 * s + k]);
        }
      }
    });
    if (!(min[0] <= max[0])) return false;
    const margin = pad * Math.max(1e-3, Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]));
    this.syncAspect();
    this.camera.frameBounds(
      min.map((v) => v - margin),
      max.map((v) => v + margin),
    );
    return true;
  }

  private cssSize(): [number, number] {
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    return [this.canvas.clientWidth || this.canvas.width / dpr, this.canvas.clientHeight || this.canvas.height / dpr];
  }

  /**
   * The posed mesh under canvas point (x, y) in CSS pixels, or null: the faces drawn there (`sides` 'drawn', what
   * a brush may touch) or any face (`'both'`: the solid the ray crosses, seen or not, for placing a bone in it).
   */
  pick(x: number, y: number, runtime: RigRuntimeLike, sides: PickSides = 'drawn'): MeshHit | null {
    if (!this.picker) return null;
    this.syncAspect();
    const [width, height] = this.cssSize();
    const ray = this.camera.rayAt(x, y, width, height, this.ray);
    return this.picker.pick(ray, runtime, this.drawnMethods, sides);
  }

  /** The drawn bone whose projected head–tail segment passes nearest (within 10 CSS pixels) to (x, y). */
  pickBone(x: number, y: number, runtime: RigRuntimeLike): string | null {
    const layout = this.boneLayout;
    if (!layout || !this.doc) return null;
    this.syncAspect();
    updateBoneSegments(layout, runtime.pose.world, this.sceneRadius * 0.1);
    const [width, height] = this.cssSize();
    const vp = this.camera.viewProjection;
    const p = this.scratch2d;
    const q = this.scratch2d.subarray(2);
    let best = -1;
    let bestDistance = BONE_PICK_PIXELS;
    const { heads, tails } = layout;
    for (let s = 0; s < layout.bones.length; s++) {
      if (!projectToCanvas(vp, heads[3 * s], heads[3 * s + 1], heads[3 * s + 2], width, height, p)) continue;
      if (!projectToCanvas(vp, tails[3 * s], tails[3 * s + 1], tails[3 * s + 2], width, height, q)) continue;
      const d = distanceToSegment2d(x, y, p[0], p[1], q[0], q[1]);
      if (d < bestDistance) {
        bestDistance = d;
        best = s;
      }
    }
    return best >= 0 ? this.doc.skeleton.bones[layout.bones[best]].name : null;
  }

  /**
   * The drawn bone whose joint (head) projects nearest to (x, y), within `radius` CSS pixels, or null.
   * Unlike `pickBone`, a click on a joint where a parent's segment ends picks the joint's own bone.
   */
  pickJoint(x: number, y: number, runtime: RigRuntimeLike, radius = BONE_PICK_PIXELS): string | null {
    const layout = this.boneLayout;
    if (!layout || !this.doc) return null;
    this.syncAspect();
    updateBoneSegments(layout, runtime.pose.world, this.sceneRadius * 0.1);
    const [width, height] = this.cssSize();
    const p = this.scratch2d;
    let best = -1;
    let bestDistance = radius;
    for (let s = 0; s < layout.bones.length; s++) {
      const h = layout.heads;
      if (!projectToCanvas(this.camera.viewProjection, h[3 * s], h[3 * s + 1], h[3 * s + 2], width, height, p))
        continue;
      const d = Math.hypot(p[0] - x, p[1] - y);
      // On a tie (joints on one spot) the later bone wins: the child, or the bone added last.
      if (d <= bestDistance) {
        bestDistance = d;
        best = s;
      }
    }
    return best >= 0 ? this.doc.skeleton.bones[layout.bones[best]].name : null;
  }

  dispose(): void {
    if (!this.contextLost) this.docGpu?.dispose();
    this.docGpu = null;
    for (const [type, listener] of this.listeners) this.canvas.removeEventListener(type, listener);
    const gpu = this.gpu;
    const programs = this.programs;
    if (programs && !this.contextLost) {
      programs.meshes.dispose();
      [programs.line, programs.bone, programs.point].forEach((p) => p?.dispose());
    }
    if (gpu && !this.contextLost) {
      const gl = this.gl;
      [gpu.octahedra, gpu.sticks, gpu.spheres, gpu.gizmo, gpu.ghosts, gpu.ghostBones, gpu.motionPaths].forEach((s) =>
        s?.dispose(),
      );
      gl.deleteVertexArray(gpu.grid.vertexArrayObject ?? null);
      [gpu.white, gpu.emptyJoints, gpu.emptyMorphs].forEach((t) => gl.deleteTexture(t));
    }
    this.gpu = null;
    this.programs = null;
    this.doc = null;
    this.picker = null;
  }
}

/**
 * Grid lines on the ground (y = 0) with unit spacing; the centre lines are the X (red) and Z (blue) axes.
 * Each line is cut into unit segments: long lines that pass behind the camera were dropped whole by
 * SwiftShader's line clipping.
 */
function gridLines(): { positions: Float32Array; colors: Float32Array } {
  const positions: number[] = [];
  const colors: number[] = [];
  const n = GRID_HALF_LINES;
  const grey = [0.36, 0.36, 0.38, 1];
  for (let i = -n; i <= n; i++) {
    const alongZ = i === 0 ? [0.25, 0.45, 0.95, 1] : grey; // line along Z at x = i
    const alongX = i === 0 ? [0.9, 0.3, 0.3, 1] : grey; // line along X at z = i
    for (let k = -n; k < n; k++) {
      positions.push(i, 0, k, i, 0, k + 1, k, 0, i, k + 1, 0, i);
      colors.push(...alongZ, ...alongZ, ...alongX, ...alongX);
    }
  }
  return { positions: new Float32Array(positions), colors: new Float32Array(colors) };
}

/**
 * A 1×1 white texture (untextured materials sample it). Plain GL rather than twgl.createTexture, which would
 * bring twgl's whole texture module (formats, cube maps, image loading) into the first-load bundle for one pixel.
 */
function whiteTexture(gl: WebGL2RenderingContext): WebGLTexture {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array([255, 255, 255, 255]));
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  return texture;
}

/** Same instances of the same meshes with the same vertex arrays: the picker can keep its entries. */
function sameStructure(a: RigDocument, b: RigDocument): boolean {
  return (
    a.instances.length === b.instances.length &&
    a.instances.every((instance, i) => {
      const other = b.instances[i];
      const before = a.meshes[instance.mesh]?.primitives ?? [];
      const after = b.meshes[other.mesh]?.primitives ?? [];
      return (
        instance.mesh === other.mesh &&
        before.length === after.length &&
        before.every((p, k) => p.positions === after[k].positions && p.vertexCount === after[k].vertexCount)
      );
    })
  );
}
