// The page's event bus (ours): the owner of a piece of state announces what happened and the
// panels that care subscribe, so the owner need not know who they are. Events:
//   'plan-shown'   a plan for the scene on screen is drawn (detail: {version})
//   'robot-moved'  the robot moved along the path (playback, a chart hover, a seek; detail:
//                  {index})
// Pure (an EventTarget): it runs under Node too.
const bus = new EventTarget();

// Call `fn(detail)` on every `type` event; returns the function that unsubscribes.
export function on(type, fn) {
  const listener = (/** @type {any} */ e) => fn(e.detail);
  bus.addEventListener(type, listener);
  return () => bus.removeEventListener(type, listener);
}

// Announce a `type` event with `detail` to every subscriber (synchronously, in order).
export function emit(type, detail = null) {
  bus.dispatchEvent(new CustomEvent(type, { detail }));
}
