// One banner under the toolbar: what happened (cause), what to do (hint), and buttons for it.
import type { ReactNode } from 'react';

export interface BannerProps {
  readonly label: string;
  /** An alert interrupts (something failed); a status waits to be read. */
  readonly urgent: boolean;
  readonly cause: ReactNode;
  readonly hint: ReactNode;
  readonly actions: readonly (readonly [label: string, run: () => void])[];
}

export function Banner({ label, urgent, cause, hint, actions }: BannerProps) {
  return (
    <div className={urgent ? 'banner error' : 'banner'} role={urgent ? 'alert' : 'status'} aria-label={label}>
      <div className="banner-text">
        <span className="cause">{cause}</span>
        <span className="hint">{hint}</span>
      </div>
      {actions.map(([text, run]) => (
        <button key={text} type="button" onClick={run}>
          {text}
        </button>
      ))}
    </div>
  );
}
