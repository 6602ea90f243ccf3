// The colours that tell the planners' paths apart (the map's ghosts, the split view, the
// Robustness chart, the key): one place, checked to stay apart under the common colour-vision
// deficiencies (protanopia, deuteranopia, tritanopia; tests/node/palette.test.mjs). Each
// ghost also has its own dash pattern (model.js GHOSTS), so colour is never the only cue.
export const PLANNER_RGB = {
  traditional: [230, 120, 0],
  improved: [0, 110, 255],
  robust: [20, 150, 70],
  // Okabe and Ito's reddish purple: the teal of before fell within 11 units (CIELAB) of
  // robust's green under tritanopia.
  guided: [204, 121, 167],
  rrt: [130, 40, 170],
  shortest: [20, 20, 20],
  path: [214, 40, 40],
};

export const rgb = (name) => `rgb(${PLANNER_RGB[name].join(',')})`;
export const rgba = (name, a) => `rgba(${PLANNER_RGB[name].join(',')},${a})`;
