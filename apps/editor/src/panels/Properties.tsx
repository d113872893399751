// The properties panel: the active bone's rest and pose transforms as numeric fields (rotation as
// Euler degrees, stored as quaternions), and the meshes' vertex and influence counts. The pose reads relative
// to the rest, as in Blender (0, 0, 1 at rest for every bone); the document keeps absolute local TRS.
import { HidePanelButton } from './PanelToggle';
import { useLayoutEffect, useMemo, useRef } from 'react';
import {
  absolutePose,
  boneIndex,
  relativePose,
  type Mesh,
  type RigDocument,
  type Transform,
  type Vec3,
} from '@bonework/skeleton';
import { setBoneRestCommand } from '../commands/boneCommands';
import { setRestMirroredCommand } from '../commands/rigCommands';
import { setBonePoseCommand } from '../commands/poseCommands';
import { clipPoseOf } from '../commands/keyCommands';
import { eulerDegreesToQuat, quatToEulerDegrees } from '../model/euler';
import { shownState } from '../store/documentSlice';
import { editorStore, useEditor } from '../store/store';
import { BindProgressBar, RigTools } from '../rigging/RigTools';
import { IkPanel } from './IkPanel';
import { SpringBonesPanel } from './SpringBonesPanel';
import { PoseLibrary } from './PoseLibrary';
import { rigOptions } from '../rigging/rigOptions';
import { PaintPanel } from '../paint/PaintPanel';
import { WeightReport } from './WeightReport';
import { NumberField } from './NumberField';

const AXES = ['X', 'Y', 'Z'] as const;

function TransformFields({
  title,
  transform,
  onChange,
}: {
  title: string;
  transform: Transform;
  onChange(t: Transform): void;
}) {
  const euler = quatToEulerDegrees(transform.rotation);
  const set3 = (v: Vec3, i: number, x: number): Vec3 => v.map((c, k) => (k === i ? x : c)) as Vec3;
  return (
    <fieldset className="transform">
      <legend>{title}</legend>
      {(
        [
          [
            'Location',
            transform.translation,
            (i: number, x: number) => onChange({ ...transform, translation: set3(transform.translation, i, x) }),
            0.01,
          ],
          [
            'Rotation',
            euler,
            (i: number, x: number) => onChange({ ...transform, rotation: eulerDegreesToQuat(set3(euler, i, x)) }),
            1,
          ],
          [
            'Scale',
            transform.scale,
            (i: number, x: number) => onChange({ ...transform, scale: set3(transform.scale, i, x) }),
            0.01,
          ],
        ] as const
      ).map(([name, values, change, step]) => (
        <div className="vector-row" key={name}>
          <span className="vector-label">
            {name}
            {name === 'Rotation' ? ' °' : ''}
          </span>
          {AXES.map((axis, i) => (
            <NumberField
              key={axis}
              label={`${title} ${name.toLowerCase()} ${axis}`}
              value={values[i]}
              step={step}
              onCommit={(x) => change(i, x)}
            />
          ))}
        </div>
      ))}
    </fieldset>
  );
}

interface MeshStats {
  readonly name: string;
  readonly vertices: number;
  readonly triangles: number;
  /** Joint/weight pairs with a weight above zero. */
  readonly influences: number;
  readonly maxPerVertex: number;
  readonly joints: number;
}

function meshStats(rig: RigDocument, mesh: Mesh, index: number): MeshStats {
  let vertices = 0,
    triangles = 0,
    influences = 0,
    maxPerVertex = 0;
  for (const p of mesh.primitives) {
    vertices += p.vertexCount;
    triangles += (p.indices ? p.indices.length : p.vertexCount) / 3;
    if (!p.skin) continue;
    const { weights, influences: n } = p.skin;
    for (let v = 0; v < weights.length; v += n) {
      let count = 0;
      for (let k = 0; k < n; k++) if (weights[v + k] > 0) count++;
      influences += count;
      if (count > maxPerVertex) maxPerVertex = count;
    }
  }
  const instance = rig.instances.find((i) => i.mesh === index);
  const joints = instance && instance.skin >= 0 ? rig.skins[instance.skin].joints.length : 0;
  return { name: mesh.name || `mesh ${index}`, vertices, triangles, influences, maxPerVertex, joints };
}

function MeshInfo({ rig, node }: { rig: RigDocument; node: string | null }) {
  const meshes = useMemo(() => rig.meshes.map((m, i) => meshStats(rig, m, i)), [rig.meshes, rig.instances, rig.skins]); // eslint-disable-line react-hooks/exhaustive-deps
  const carried = node ? rig.instances.filter((i) => i.node === node).map((i) => i.mesh) : [];
  const shown = carried.length ? carried.map((i) => meshes[i]) : meshes;
  if (shown.length === 0) return <p className="empty">No meshes.</p>;
  return (
    <section aria-label="Mesh statistics">
      <h3>{carried.length ? 'Mesh' : 'Meshes'}</h3>
      <table className="stats">
        <thead>
          <tr>
            <th scope="col">Mesh</th>
            <th scope="col">Vertices</th>
            <th scope="col">Influences</th>
            <th scope="col">Joints</th>
          </tr>
        </thead>
        <tbody>
          {shown.map((m) => (
            <tr key={m.name}>
              <th scope="row">{m.name}</th>
              <td>{m.vertices.toLocaleString('en')}</td>
              <td title={`up to ${m.maxPerVertex} per vertex`}>{m.influences.toLocaleString('en')}</td>
              <td>{m.joints}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </section>
  );
}

export function Properties() {
  const rig = useEditor((s) => shownState(s).rig);
  const pose = useEditor((s) => shownState(s).pose);
  const active = useEditor((s) => s.active);
  const mode = useEditor((s) => s.mode);
  const playback = useEditor((s) => s.playback);
  const i = active ? boneIndex(rig.skeleton, active) : -1;
  const bone = i >= 0 ? rig.skeleton.bones[i] : null;
  const run = (command: Parameters<ReturnType<typeof editorStore.getState>['run']>[0]) =>
    editorStore.getState().run(command);
  // Each mode shows different things first (Weight Paint: the brush), so a new mode starts at the top.
  const panel = useRef<HTMLElement>(null);
  useLayoutEffect(() => {
    if (panel.current) panel.current.scrollTop = 0;
  }, [mode]);

  return (
    <aside className="properties panel" aria-label="Properties" ref={panel}>
      <div className="panel-head">
        <h2 className="panel-title">Properties</h2>
        <HidePanelButton panel="properties" />
        <BindProgressBar />
      </div>
      {/* In Weight Paint mode the brush comes first (it is what the mode is for); in the others PaintPanel is empty. */}
      <PaintPanel />
      <WeightReport />
      {bone ? (
        <>
          <dl className="bone-facts">
            <dt>Bone</dt>
            <dd>{bone.name}</dd>
            <dt>Parent</dt>
            <dd>{bone.parent >= 0 ? rig.skeleton.bones[bone.parent].name : '—'}</dd>
          </dl>
          <TransformFields
            title="Rest"
            transform={bone.rest}
            onChange={(t) =>
              run(
                mode === 'edit'
                  ? setRestMirroredCommand(rig.skeleton, bone.name, t, rigOptions())
                  : setBoneRestCommand(bone.name, t, false),
              )
            }
          />
          <p className="hint">
            {mode === 'edit'
              ? 'Edit mode: the mesh keeps its shape (rebind).'
              : 'The mesh follows the rest pose; in Edit mode it keeps its shape.'}
          </p>
          {mode === 'edit' ? (
            // Edit mode shows and edits the rest pose: a pose typed here would change nothing in sight.
            <p className="hint">The pose is set in Pose mode.</p>
          ) : (
            <>
              <p className="hint">
                Pose: relative to the rest (0, 0, 1 at rest), set by hand in Pose mode (G/R/S or these fields); it never
                changes the rest or the bind.
              </p>
              <TransformFields
                title="Pose"
                transform={relativePose(
                  bone.rest,
                  pose[bone.name] ?? clipPoseOf({ rig, pose }, playback.clip, playback.time, bone.name),
                )}
                onChange={(t) => run(setBonePoseCommand(bone.name, absolutePose(bone.rest, t)))}
              />
            </>
          )}
          {mode !== 'edit' && pose[bone.name] && (
            <button
              type="button"
              onClick={() => run(setBonePoseCommand(bone.name, null, `Clear pose of "${bone.name}"`))}
            >
              Clear pose
            </button>
          )}
        </>
      ) : (
        <p className="empty">Select a bone in the outliner or the viewport.</p>
      )}
      <MeshInfo rig={rig} node={bone?.name ?? null} />
      <RigTools />
      <IkPanel />
      <SpringBonesPanel />
      <PoseLibrary />
    </aside>
  );
}
