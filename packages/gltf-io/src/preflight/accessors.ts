// Accessors: valid types, sane counts, every element inside its bufferView; and a bounded reader for the checks
// that look at values (joints, weights, indices, keyframe times).
import type { BufferData } from './buffers';
import { describe, fail, indexAt, intAt, list, objectAt, oneOf, type Json } from './json';

const COMPONENT_SIZE: Readonly<Record<number, number>> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const FLOAT16 = 5131; // KHR_accessor_float16
const FLOAT64 = 5130; // KHR_accessor_float64
const COMPONENTS: Readonly<Record<string, number>> = {
  SCALAR: 1,
  VEC2: 2,
  VEC3: 3,
  VEC4: 4,
  MAT2: 4,
  MAT3: 9,
  MAT4: 16,
};
const INDEX_TYPES = [5121, 5123, 5125] as const;

/** No glTF accessor has more elements than a signed 32-bit count; beyond that is a corrupt or hostile file. */
const MAX_COUNT = 2 ** 31 - 1;

/** Where one accessor's elements live, after its layout was checked. */
export interface AccessorLayout {
  readonly type: string;
  readonly componentType: number;
  readonly componentSize: number;
  readonly components: number;
  readonly normalized: boolean;
  readonly count: number;
  /** Absolute byte offset of element 0 inside its buffer, or -1 when the accessor has no bufferView (zeros). */
  readonly byteOffset: number;
  readonly byteStride: number;
  readonly buffer: number;
  readonly sparse: SparseLayout | null;
}

interface SparseLayout {
  readonly count: number;
  readonly indices: {
    readonly buffer: number;
    readonly byteOffset: number;
    readonly componentType: number;
    readonly componentSize: number;
  };
  readonly values: { readonly buffer: number; readonly byteOffset: number };
}

/**
 * Checks every accessor and returns their layouts. `budget` bounds the total bytes a loader allocates for
 * accessor arrays (each accessor is copied out of its buffer, zero-filled ones are allocated): files whose
 * accessors add up to far more than the file itself are rejected before anything is allocated.
 */
export function checkAccessors(root: Json, buffers: BufferData, budget: number): AccessorLayout[] {
  const used = new Set((root.extensionsUsed as string[] | undefined) ?? []);
  const sizes: Record<number, number> = { ...COMPONENT_SIZE };
  // Loaders need Float16Array for these (Node 20 has none); the extension check rejects them without it.
  if (used.has('KHR_accessor_float16')) sizes[FLOAT16] = 2;
  if (used.has('KHR_accessor_float64')) sizes[FLOAT64] = 8;
  const views = list(root, 'bufferViews');
  let allocated = 0;

  return list(root, 'accessors').map((accessor, i) => {
    const path = `accessors[${i}]`;
    const componentType = accessor.componentType;
    if (typeof componentType !== 'number' || !(componentType in sizes)) {
      fail('invalid', `${path}.componentType`, `is ${describe(componentType)}, not a glTF component type`);
    }
    const type = accessor.type;
    if (typeof type !== 'string' || !(type in COMPONENTS))
      fail('invalid', `${path}.type`, `is ${describe(type)}, not SCALAR, VEC2..4 or MAT2..4`);
    if (accessor.normalized !== undefined && typeof accessor.normalized !== 'boolean')
      fail('invalid', `${path}.normalized`, `must be a boolean, is ${describe(accessor.normalized)}`);
    const count = accessor.count;
    if (typeof count === 'number' && Number.isInteger(count) && count > MAX_COUNT) {
      fail('absurd-count', path, `claims ${count} elements, more than any glTF file can hold`);
    }
    intAt(accessor, 'count', path, undefined, 1);
    const componentSize = sizes[componentType];
    const components = COMPONENTS[type];
    const elementSize = paddedElementSize(type, componentSize);
    const c = count as number;

    allocated += c * components * componentSize;
    if (allocated > budget) {
      fail(
        'absurd-count',
        path,
        `claims ${c} ${type} elements (${c * components * componentSize} bytes), far beyond the ${budget} bytes this file can back`,
      );
    }

    let buffer = -1;
    let byteOffset = -1;
    let byteStride = elementSize;
    if (accessor.bufferView !== undefined) {
      const v = indexAt(accessor.bufferView, views.length, `${path}.bufferView`, 'bufferViews');
      const view = views[v];
      const offset = intAt(accessor, 'byteOffset', path, 0);
      const viewOffset = (view.byteOffset as number | undefined) ?? 0;
      const viewLength = view.byteLength as number;
      if ((viewOffset + offset) % componentSize !== 0) {
        fail(
          'invalid',
          `${path}.byteOffset`,
          `element data starts at byte ${viewOffset + offset} of its buffer, not a multiple of the ${componentSize}-byte component size`,
        );
      }
      byteStride = (view.byteStride as number | undefined) ?? elementSize;
      if (byteStride < elementSize)
        fail('invalid', path, `elements of ${elementSize} bytes do not fit bufferViews[${v}].byteStride ${byteStride}`);
      const end = offset + byteStride * (c - 1) + elementSize;
      if (end > viewLength)
        fail('out-of-bounds', path, `reads ${end - viewLength} bytes past the end of bufferViews[${v}]`);
      buffer = view.buffer as number;
      byteOffset = viewOffset + offset;
    } else if (accessor.byteOffset !== undefined) {
      fail('invalid', `${path}.byteOffset`, 'is set but the accessor has no bufferView');
    }

    const sparse =
      accessor.sparse === undefined
        ? null
        : checkSparse(accessor.sparse, c, components * componentSize, componentSize, views, `${path}.sparse`);
    if (sparse) {
      allocated += sparse.count * (sparse.indices.componentSize + components * componentSize);
      checkSparseIndices(sparse, c, buffers, `${path}.sparse.indices`);
    }
    return {
      type,
      componentType,
      componentSize,
      components,
      normalized: accessor.normalized === true,
      count: c,
      byteOffset,
      byteStride,
      buffer,
      sparse,
    };
  });
}

const FLOAT_TYPES: ReadonlySet<number> = new Set([5126, FLOAT16, FLOAT64]);

/**
 * Every float value is a number (the Khronos validator's ACCESSOR_INVALID_FLOAT): a NaN or infinite position,
 * normal or key is drawn and exported as garbage by every loader, and no repair can guess what it meant.
 * Runs after the checks that name the use (weights, keyframes, inverse bind matrices), for whatever they
 * do not cover.
 */
export function checkFiniteFloats(
  accessors: readonly AccessorLayout[],
  buffers: BufferData,
  alreadyChecked: ReadonlySet<number>,
): void {
  accessors.forEach((layout, a) => {
    if (alreadyChecked.has(a)) return;
    if (!FLOAT_TYPES.has(layout.componentType) || (layout.byteOffset < 0 && !layout.sparse)) return; // zeros
    const values = readAccessor(layout, buffers);
    if (!values) return;
    const i = firstNonFinite(values);
    if (i >= 0) {
      const element = Math.floor(i / layout.components);
      fail('invalid', `accessors[${a}]`, `element ${element} is ${describeFloat(values, element, layout.components)}`);
    }
  });
}

/** The common case in a loop of its own, so that it stays monomorphic. */
function firstNonFinite32(values: Float32Array): number {
  // An all-ones exponent is NaN or ±Infinity: one integer test per value on the raw bits.
  const bits = new Uint32Array(values.buffer, values.byteOffset, values.length);
  for (let i = 0; i < bits.length; i++) if ((bits[i] & 0x7f800000) === 0x7f800000) return i;
  return -1;
}

/** The index of the first NaN or ±Infinity, or −1. */
export function firstNonFinite(values: AccessorValues): number {
  if (values instanceof Float32Array) return firstNonFinite32(values);
  for (let i = 0; i < values.length; i++) {
    const x = values[i];
    if (x - x !== 0) return i; // 0 for every finite number, NaN for NaN and ±Infinity
  }
  return -1;
}

function describeFloat(values: AccessorValues, element: number, components: number): string {
  const parts = Array.from({ length: components }, (_, c) => values[element * components + c]);
  const bad = parts.find((x) => x - x !== 0)!;
  const shown = components === 1 ? '' : ` (${parts.join(', ')})`;
  return `${Number.isNaN(bad) ? 'NaN' : bad > 0 ? 'Infinity' : '-Infinity'}${shown}; float values must be finite numbers`;
}

function checkSparse(
  value: unknown,
  accessorCount: number,
  elementBytes: number,
  valueAlign: number,
  views: Json[],
  path: string,
): SparseLayout {
  const sparse = objectAt(value, path);
  const count = intAt(sparse, 'count', path, undefined, 1);
  if (count > accessorCount)
    fail('out-of-bounds', `${path}.count`, `${count} sparse elements exceed the accessor's count ${accessorCount}`);
  const indices = objectAt(sparse.indices, `${path}.indices`);
  const componentType = oneOf(indices, 'componentType', INDEX_TYPES, `${path}.indices`);
  if (componentType === undefined) fail('invalid', `${path}.indices.componentType`, 'is required');
  const componentSize = COMPONENT_SIZE[componentType];
  const indexRange = sparseRange(indices, count * componentSize, componentSize, views, `${path}.indices`);
  const valueRange = sparseRange(
    objectAt(sparse.values, `${path}.values`),
    count * elementBytes,
    valueAlign,
    views,
    `${path}.values`,
  );
  return { count, indices: { ...indexRange, componentType, componentSize }, values: valueRange };
}

function sparseRange(
  part: Json,
  bytes: number,
  align: number,
  views: Json[],
  path: string,
): { buffer: number; byteOffset: number } {
  if (part.bufferView === undefined) fail('invalid', `${path}.bufferView`, 'is required');
  const v = indexAt(part.bufferView, views.length, `${path}.bufferView`, 'bufferViews');
  const view = views[v];
  // Loaders read sparse data tightly packed; a stride would make them read it interleaved.
  if (view.byteStride !== undefined) fail('invalid', `bufferViews[${v}]`, `has a byteStride but is used by ${path}`);
  const offset = intAt(part, 'byteOffset', path, 0);
  const viewOffset = (view.byteOffset as number | undefined) ?? 0;
  if ((viewOffset + offset) % align !== 0)
    fail('invalid', `${path}.byteOffset`, `starts at byte ${viewOffset + offset}, not a multiple of ${align}`);
  const end = offset + bytes;
  const viewLength = view.byteLength as number;
  if (end > viewLength)
    fail('out-of-bounds', path, `reads ${end - viewLength} bytes past the end of bufferViews[${v}]`);
  return { buffer: view.buffer as number, byteOffset: viewOffset + offset };
}

/** Loaders write sparse values at these indices: each must be inside the accessor, in increasing order. */
function checkSparseIndices(sparse: SparseLayout, accessorCount: number, buffers: BufferData, path: string): void {
  const data = buffers[sparse.indices.buffer];
  if (!data) return;
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  let previous = -1;
  for (let s = 0; s < sparse.count; s++) {
    const index = readComponent(
      view,
      sparse.indices.byteOffset + s * sparse.indices.componentSize,
      sparse.indices.componentType,
      false,
    );
    if (index >= accessorCount)
      fail('out-of-bounds', path, `element ${s} is ${index}, not below the accessor's count ${accessorCount}`);
    // The spec requires strictly increasing indices; loaders that rely on it overwrite or skip elements otherwise.
    if (index <= previous)
      fail(
        'invalid',
        path,
        `element ${s} is ${index}, not above element ${s - 1} (${previous}); sparse indices must strictly increase`,
      );
    previous = index;
  }
}

/** Matrix columns are padded to 4 bytes (spec 3.6.2.4); everything else is tightly packed. */
function paddedElementSize(type: string, componentSize: number): number {
  const columns = type === 'MAT2' ? 2 : type === 'MAT3' ? 3 : type === 'MAT4' ? 4 : 0;
  if (!columns) return COMPONENTS[type] * componentSize;
  return columns * align4(columns * componentSize);
}

function align4(n: number): number {
  return (n + 3) & ~3;
}

/** An accessor's values as `readAccessor` gives them: element-major, `count × components`. */
export type AccessorValues = ArrayLike<number>;

/**
 * All values of an accessor, element-major (`count × components`), sparse substitution applied and
 * normalized integers mapped to [0, 1] / [-1, 1]. Only called after checkAccessors, so every read is in bounds
 * and any copy is bounded by the accessor budget. null when the bytes are not available (meshopt fallback).
 *
 * The common case (tightly packed, aligned, not normalized, not sparse) is a view of the file's bytes, not a
 * copy: the checks only read, and BrainStem's preflight spent most of its time copying through a DataView.
 */
export function readAccessor(layout: AccessorLayout, buffers: BufferData): AccessorValues | null {
  const { count, components, componentSize, componentType, normalized } = layout;
  const length = count * components;
  const packed = components * componentSize;
  if (layout.byteOffset >= 0) {
    const data = buffers[layout.buffer];
    if (!data) return null;
    const start = data.byteOffset + layout.byteOffset;
    const viewable = componentType !== FLOAT16 && start % componentSize === 0;
    if (viewable && !layout.sparse && !normalized && layout.byteStride === packed) {
      return typedView(componentType, data.buffer, start, length);
    }
    if (
      viewable &&
      layout.byteStride % componentSize === 0 &&
      paddedElementSize(layout.type, componentSize) === packed
    ) {
      // Strided or normalized: one typed view over the whole range, copied element by element.
      const stride = layout.byteStride / componentSize;
      const source = typedView(componentType, data.buffer, start, (count - 1) * stride + components);
      const out = new Float64Array(length);
      const divisor = normalized ? (NORMALIZE_DIVISOR[componentType] ?? 1) : 1;
      for (let i = 0; i < count; i++) {
        for (let c = 0; c < components; c++) out[i * components + c] = source[i * stride + c] / divisor;
      }
      if (normalized && SIGNED.has(componentType)) for (let i = 0; i < length; i++) out[i] = Math.max(out[i], -1);
      return applySparse(layout, buffers, out);
    }
    return applySparse(layout, buffers, readThroughDataView(layout, data));
  }
  return applySparse(layout, buffers, new Float64Array(length));
}

/** readComponent's normalization (uint32 and floats are read as they are). */
const NORMALIZE_DIVISOR: Readonly<Record<number, number>> = { 5120: 127, 5121: 255, 5122: 32767, 5123: 65535 };
const SIGNED = new Set([5120, 5122]);

function typedView(componentType: number, buffer: ArrayBufferLike, byteOffset: number, length: number): AccessorValues {
  switch (componentType) {
    case 5120:
      return new Int8Array(buffer, byteOffset, length);
    case 5121:
      return new Uint8Array(buffer, byteOffset, length);
    case 5122:
      return new Int16Array(buffer, byteOffset, length);
    case 5123:
      return new Uint16Array(buffer, byteOffset, length);
    case 5125:
      return new Uint32Array(buffer, byteOffset, length);
    case FLOAT64:
      return new Float64Array(buffer, byteOffset, length);
    default:
      return new Float32Array(buffer, byteOffset, length);
  }
}

/** Unaligned data, padded matrix columns, float16: component by component. */
function readThroughDataView(layout: AccessorLayout, data: Uint8Array): Float64Array {
  const { count, components, componentSize, componentType, normalized } = layout;
  const out = new Float64Array(count * components);
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const matrix = layout.type.startsWith('MAT');
  const columnRows = matrix ? Math.sqrt(components) : components;
  const columnBytes = matrix ? align4(columnRows * componentSize) : components * componentSize;
  for (let i = 0; i < count; i++) {
    const element = layout.byteOffset + i * layout.byteStride;
    for (let c = 0; c < components; c++) {
      const offset = element + Math.floor(c / columnRows) * columnBytes + (c % columnRows) * componentSize;
      out[i * components + c] = readComponent(view, offset, componentType, normalized);
    }
  }
  return out;
}

/** Writes the sparse values over the base values (a copy, never the file's bytes). */
function applySparse(layout: AccessorLayout, buffers: BufferData, out: Float64Array): Float64Array | null {
  const { components, componentSize, componentType, normalized } = layout;
  const sparse = layout.sparse;
  if (sparse) {
    const indexData = buffers[sparse.indices.buffer];
    const valueData = buffers[sparse.values.buffer];
    if (!indexData || !valueData) return null;
    const indexView = new DataView(indexData.buffer, indexData.byteOffset, indexData.byteLength);
    const valueView = new DataView(valueData.buffer, valueData.byteOffset, valueData.byteLength);
    for (let s = 0; s < sparse.count; s++) {
      const target = readComponent(
        indexView,
        sparse.indices.byteOffset + s * sparse.indices.componentSize,
        sparse.indices.componentType,
        false,
      );
      for (let c = 0; c < components; c++) {
        const offset = sparse.values.byteOffset + (s * components + c) * componentSize;
        out[target * components + c] = readComponent(valueView, offset, componentType, normalized);
      }
    }
  }
  return out;
}

function readComponent(view: DataView, offset: number, componentType: number, normalized: boolean): number {
  switch (componentType) {
    case 5120:
      return normalized ? Math.max(view.getInt8(offset) / 127, -1) : view.getInt8(offset);
    case 5121:
      return normalized ? view.getUint8(offset) / 255 : view.getUint8(offset);
    case 5122:
      return normalized ? Math.max(view.getInt16(offset, true) / 32767, -1) : view.getInt16(offset, true);
    case 5123:
      return normalized ? view.getUint16(offset, true) / 65535 : view.getUint16(offset, true);
    case 5125:
      return view.getUint32(offset, true);
    case 5126:
      return view.getFloat32(offset, true);
    case FLOAT64:
      return view.getFloat64(offset, true);
    case FLOAT16:
      return halfToFloat(view.getUint16(offset, true));
    default:
      return NaN;
  }
}

function halfToFloat(h: number): number {
  const exponent = (h >> 10) & 0x1f;
  const fraction = h & 0x3ff;
  const sign = h & 0x8000 ? -1 : 1;
  if (exponent === 0) return sign * 2 ** -14 * (fraction / 1024);
  if (exponent === 0x1f) return fraction ? NaN : sign * Infinity;
  return sign * 2 ** (exponent - 15) * (1 + fraction / 1024);
}
