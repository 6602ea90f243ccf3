// Assemble the npm package `apf-playground` (ours) in target/npm/apf-playground
// from the two wasm-pack builds (`make wasm-node`: pkg-node/, Node; `make wasm-web`: www/pkg/,
// browsers and bundlers), the README for npm (npm/README.md), the CHANGELOG and the declared
// types (npm/types/api.d.ts). The generated declarations type every JavaScript value as `any`;
// here each `any` whose shape is known is replaced by its type, and the build fails if one is
// left. `make package` runs it; `npm pack target/npm/apf-playground` makes the tarball.
import { readFileSync, writeFileSync, mkdirSync, copyFileSync, rmSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const out = `${root}target/npm/apf-playground`;
const builds = { node: `${root}pkg-node`, web: `${root}www/pkg` };
for (const [target, dir] of Object.entries(builds)) {
  if (!existsSync(`${dir}/apf.js`)) {
    console.error(`npm-package: no ${target} build at ${dir} (run make wasm-node wasm-web first)`);
    process.exit(2);
  }
}
const version = /^version\s*=\s*"([^"]+)"/m.exec(readFileSync(`${root}Cargo.toml`, 'utf8'))[1];

// Each `any` of the generated declarations whose shape is known, and its type.
const TYPES = [
  ['summary(): any;', 'summary(): SweepRow[];'],
  ['addShape(obstacle: any): number;', 'addShape(obstacle: Obstacle): number;'],
  ['static defaultParams(): any;', 'static defaultParams(): Params;'],
  [/forceAt\((.*)\): any;/, 'forceAt($1): Forces;'],
  ['improvements(): any;', 'improvements(): Improvements;'],
  ['loadScenario(scenario: any): void;', 'loadScenario(scenario: Scenario | string): void;'],
  ['constructor(scenario: any);', 'constructor(scenario: Scenario | string);'],
  [/paintField\((.*)\): any;/, 'paintField($1): PaintedField;'],
  ['params(): any;', 'params(): Params;'],
  ['planPacked(): any;', 'planPacked(): PackedResult;'],
  [/planRrt\((.*)\): any;/, 'planRrt($1): RrtResult;'],
  [/planWithPacked\((.*)\): any;/, 'planWithPacked($1): PackedResult;'],
  [/planWith\((.*)\): any;/, 'planWith($1): PlanResult;'],
  ['plan(): any;', 'plan(): PlanResult;'],
  ['scenario(): any;', 'scenario(): Scenario;'],
  [/seenMap\((.*)\): any;/, 'seenMap($1): SeenMap;'],
  [/seenTracks\((.*)\): any;/, 'seenTracks($1): SeenTracks;'],
  ['setParams(params: any): void;', 'setParams(params: Partial<Params>): void;'],
  ['setShape(index: number, obstacle: any): void;', 'setShape(index: number, obstacle: Obstacle): void;'],
  ['setToggles(toggles: any): void;', "setToggles(toggles: Partial<Improvements> | 'traditional' | 'improved' | 'robust' | 'guided'): void;"],
  ['shortestPath(): any;', 'shortestPath(): ShortestPath | null;'],
  ['vehicleParams(name: string): any;', 'vehicleParams(name: string): Params;'],
  ['export function flatLayout(): any;', 'export function flatLayout(): FlatLayout;'],
  ['export function planners(): any;', 'export function planners(): PlannerInfo[];'],
  ['export function randomScenario(seed: number): any;', 'export function randomScenario(seed: number): Scenario;'],
  ['export function toggleInfo(): any;', 'export function toggleInfo(): ToggleInfo[];'],
  ['export function paramInfo(): any;', 'export function paramInfo(): ParamInfo[];'],
  // It takes anything and says what is wrong with it.
  ['export function validateScenario(scenario: any): string[];', 'export function validateScenario(scenario: unknown): string[];'],
];
const NAMES = ['Obstacle', 'Scenario', 'Params', 'Improvements', 'PlanResult', 'PackedResult', 'RrtResult', 'ShortestPath',
  'Forces', 'PlannerInfo', 'ToggleInfo', 'ParamInfo', 'SweepRow', 'SeenMap', 'SeenTracks', 'FlatLayout', 'PaintedField'];

export function typed(generated, target) {
  let text = generated;
  for (const [from, to] of TYPES) {
    const before = text;
    text = typeof from === 'string' ? text.split(from).join(to) : text.replace(new RegExp(from, 'g'), to);
    if (text === before) throw new Error(`npm-package: the ${target} declarations no longer contain ${from}: update TYPES`);
  }
  // Only the wasm-bindgen internals (the raw exports listed in `interface InitOutput`) may
  // keep a loose type.
  let internal = false;
  const loose = text.split('\n').map((l, i) => [i + 1, l]).filter(([, l]) => {
    if (/^export interface InitOutput\b/.test(l)) internal = true;
    const skip = internal || /^\s*(\*|\/\/|\/\*)/.test(l);
    if (internal && /^}/.test(l)) internal = false;
    return !skip && /\bany\b/.test(l);
  });
  if (loose.length) throw new Error(`npm-package: ${target} declarations still type these as any:\n${loose.map(([i, l]) => `  ${i}: ${l.trim()}`).join('\n')}`);
  // wasm-bindgen's classes declare `[Symbol.dispose]` (TypeScript 5.2's disposable library).
  return `/// <reference lib="esnext.disposable" />\nimport type { ${NAMES.join(', ')} } from './api.js';\nexport * from './api.js';\n${text}`;
}

function main() {
  rmSync(out, { recursive: true, force: true });
  for (const d of ['node', 'web', 'types']) mkdirSync(`${out}/${d}`, { recursive: true });
  for (const [target, dir] of Object.entries(builds)) {
    copyFileSync(`${dir}/apf.js`, `${out}/${target}/apf.js`);
    copyFileSync(`${dir}/apf_bg.wasm`, `${out}/${target}/apf_bg.wasm`);
    // Node reads each folder's module kind from its nearest package.json.
    writeFileSync(`${out}/${target}/package.json`, `${JSON.stringify({ type: target === 'node' ? 'commonjs' : 'module' })}\n`);
    // The Node build is CommonJS and the web build an ES module: their declarations say so.
    writeFileSync(`${out}/types/${target}.${target === 'node' ? 'd.cts' : 'd.mts'}`, typed(readFileSync(`${dir}/apf.d.ts`, 'utf8'), target));
  }
  copyFileSync(`${root}npm/types/api.d.ts`, `${out}/types/api.d.ts`);
  copyFileSync(`${root}npm/README.md`, `${out}/README.md`);
  copyFileSync(`${root}CHANGELOG.md`, `${out}/CHANGELOG.md`);
  for (const l of ['LICENSE-MIT', 'LICENSE-APACHE']) if (existsSync(`${builds.node}/${l}`)) copyFileSync(`${builds.node}/${l}`, `${out}/${l}`);
  const pkg = {
    name: 'apf-playground',
    version,
    description: 'The improved Artificial Potential Field local path planner (and our planners, RRT and the exact shortest path) compiled to WebAssembly, for Node and browsers',
    license: 'MIT OR Apache-2.0',
    keywords: ['path-planning', 'potential-field', 'robotics', 'wasm', 'apf', 'rrt'],
    files: ['node/', 'web/', 'types/', 'README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE'],
    // Node gets the build that loads its wasm synchronously; browsers and bundlers the one
    // with an `init()` that fetches it.
    exports: {
      '.': {
        node: { types: './types/node.d.cts', default: './node/apf.js' },
        default: { types: './types/web.d.mts', default: './web/apf.js' },
      },
      './node': { types: './types/node.d.cts', default: './node/apf.js' },
      './web': { types: './types/web.d.mts', default: './web/apf.js' },
      './web/apf_bg.wasm': './web/apf_bg.wasm',
      './package.json': './package.json',
    },
    main: './node/apf.js',
    types: './types/node.d.cts',
    sideEffects: false,
  };
  writeFileSync(`${out}/package.json`, `${JSON.stringify(pkg, null, 2)}\n`);
  console.log(`npm package apf-playground ${version} in ${out}`);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) main();
