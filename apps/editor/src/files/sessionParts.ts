// Autosave writes what changed. Each mesh, image and clip of the document is a record of its own ("part:…"),
// written when it first appears and referenced by key from the document record; the document is immutable, so
// an object written once never changes, and an edit that keeps a 100k-vertex mesh rewrites only the small
// document record (identity decides what changed, as export does in gltf-io's writeBack).
import { SerializeError, type RigDocument } from '@bonework/skeleton';
import type { EditState } from '../model/editState';

export const PART_PREFIX = 'part:';
/** The document lists whose items are stored as parts. */
const PART_LISTS = ['meshes', 'images', 'clips'] as const;

interface PartRef {
  readonly $part: string;
}

const isRef = (value: unknown): value is PartRef =>
  typeof value === 'object' && value !== null && typeof (value as PartRef).$part === 'string';

/** The records of one save: the edit state with its parts as references, the parts to put, the keys to delete. */
export interface SplitSession {
  readonly edit: unknown;
  readonly put: Readonly<Record<string, unknown>>;
  readonly remove: readonly string[];
  /** Every part key the document record references. */
  readonly keys: readonly string[];
}

/** What this tab knows of the parts in storage: which object each key holds, and which keys are there. */
export class SessionParts {
  private readonly keyOf = new WeakMap<object, string>();
  private stored: Set<string>;
  private serial = 0;
  /** Keys unique across tabs and reloads: a time, a random word, a counter. */
  private readonly prefix = `${PART_PREFIX}${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}-`;

  /** `stored`: the part keys in storage (the next save deletes those its document does not use). */
  constructor(stored: Iterable<string> = []) {
    this.stored = new Set(stored);
  }

  /** `edit` as records, putting only the parts not already in storage and deleting those it no longer uses. */
  split(edit: EditState): SplitSession {
    const put: Record<string, unknown> = {};
    const keys: string[] = [];
    const rig: Record<string, unknown> = { ...edit.rig };
    for (const list of PART_LISTS) {
      rig[list] = (edit.rig[list] as readonly object[]).map((item): PartRef => {
        let key = this.keyOf.get(item);
        if (key === undefined) {
          key = `${this.prefix}${(this.serial++).toString(36)}`;
          this.keyOf.set(item, key);
        }
        if (!this.stored.has(key)) put[key] = item;
        keys.push(key);
        return { $part: key };
      });
    }
    const used = new Set(keys);
    return { edit: { ...edit, rig }, put, remove: [...this.stored].filter((k) => !used.has(k)), keys };
  }

  /** A split was written: storage now holds exactly its parts. */
  committed(split: SplitSession): void {
    this.stored = new Set(split.keys);
  }

  /** The part keys a stored edit state references (none in a record that holds its parts inline). */
  static referenced(edit: unknown): string[] {
    const rig = (edit as { rig?: Record<string, unknown> } | null)?.rig;
    if (typeof rig !== 'object' || rig === null) return [];
    return PART_LISTS.flatMap((list) => (Array.isArray(rig[list]) ? rig[list].filter(isRef).map((r) => r.$part) : []));
  }

  /**
   * The stored edit state with its references replaced by the parts in `records`; a part that is missing is a
   * SerializeError naming where it was referenced. Remembers which object each key holds, so that nothing is
   * written again.
   */
  join(edit: unknown, records: Readonly<Record<string, unknown>>): unknown {
    const rig = (edit as { rig?: Record<string, unknown> } | null)?.rig;
    if (typeof rig !== 'object' || rig === null) return edit;
    const joined: Record<string, unknown> = { ...rig };
    const found: [object, string][] = [];
    for (const list of PART_LISTS) {
      if (!Array.isArray(rig[list])) continue;
      joined[list] = rig[list].map((item: unknown, i) => {
        if (!isRef(item)) return item;
        const part = records[item.$part];
        if (typeof part !== 'object' || part === null)
          throw new SerializeError(`edit.rig.${list}[${i}]`, `its record "${item.$part}" is missing`);
        found.push([part, item.$part]);
        return part;
      });
    }
    for (const [part, key] of found) this.keyOf.set(part, key);
    return { ...(edit as object), rig: joined as unknown as RigDocument };
  }
}
