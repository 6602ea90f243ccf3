// The map's colours, in one place (ours): every colour the map, the split maps, the key and
// Save PNG paint with, read once from the CSS tokens `--map-*` (and the key's stronger
// swatches, `--key-*`) of www/style.css. The planners' own colours are palette.js's (checked
// apart under colour-vision deficiencies). `C.obstacle` is the value of `--map-obstacle`.
/** @type {Map<string, string>} */
const read = new Map();

// The CSS token of a colour's name: `influenceFill` is `--map-influence-fill`, a key swatch's
// `keyContour` is `--key-contour`.
export function tokenOf(name) {
  const dashed = name.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);
  return name.startsWith('key') ? `--${dashed}` : `--map-${dashed}`;
}

function colorOf(name) {
  let v = read.get(name);
  if (v === undefined) {
    const token = tokenOf(name);
    v = getComputedStyle(document.documentElement).getPropertyValue(token).trim();
    if (!v) throw new Error(`the map colour ${token} is not defined in www/style.css`);
    read.set(name, v);
  }
  return v;
}

/** @type {Record<string, string>} each colour by its role (read on first use) */
export const C = new Proxy({}, { get: (_, name) => colorOf(String(name)) });
