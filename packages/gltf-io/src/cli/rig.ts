// The `rig` command line: `npm run rig -- <command>` from the repository root, or the package bin.
// Exit codes: 0 success, 1 invalid input (one line on stderr), 2 wrong usage.
import { pathToFileURL } from 'node:url';
import { UsageError, type Command, type Output } from './args';
import { info } from './commands/info';
import { validate } from './commands/validate';
import { convert } from './commands/convert';
import { pose } from './commands/pose';
import { autoweights } from './autoweights';
import { retarget } from './commands/retarget';
import { autorig } from './commands/autorig';
import { transferWeights } from './commands/transferWeights';

/** Commands by name. */
export const COMMANDS: readonly Command[] = [
  info,
  validate,
  convert,
  pose,
  autoweights,
  autorig,
  retarget,
  transferWeights,
];

const HELP = `rig: Bonework's glTF tool

usage: rig <command> [options]      rig <command> --help

${COMMANDS.map((c) => `  ${c.name.padEnd(16)} ${c.summary}`).join('\n')}

Exit codes: 0 success, 1 invalid input, 2 wrong usage. --debug prints stack traces.`;

/** Runs one command line and resolves to its exit code; never throws. */
export async function runRig(argv: readonly string[], output: Output): Promise<number> {
  const debug = argv.includes('--debug');
  const args = argv.filter((arg) => arg !== '--debug');
  const [name, ...rest] = args;
  if (name === undefined || name === '--help' || name === '-h' || name === 'help') {
    output.out(HELP);
    return name === undefined ? 2 : 0;
  }
  const command = COMMANDS.find((c) => c.name === name);
  if (!command) {
    output.err(`rig: unknown command "${name}" (try rig --help)`);
    return 2;
  }
  if (rest.includes('--help') || rest.includes('-h')) {
    output.out(command.usage);
    return 0;
  }
  try {
    return await command.run(rest, output);
  } catch (error) {
    const usage = error instanceof UsageError;
    const message = error instanceof Error ? error.message : String(error);
    output.err(`rig ${name}: ${message.split('\n')[0]}${usage ? ` (try rig ${name} --help)` : ''}`);
    if (debug && error instanceof Error && error.stack) output.err(error.stack);
    return usage ? 2 : 1;
  }
}

const isMain = process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href;
if (isMain) {
  const output: Output = {
    out: (text) => void process.stdout.write(text + '\n'),
    err: (text) => void process.stderr.write(text + '\n'),
  };
  void runRig(process.argv.slice(2), output).then((code) => {
    process.exitCode = code;
  });
}
