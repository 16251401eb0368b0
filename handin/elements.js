// How the hand-in page builds its DOM: one element with its properties and children, so the
// page's parts (the pages' results, the self-check's scenes, the zip's problems) read as the
// tree they make rather than as a run of appendChild calls.

/** A `tag` element with `props` assigned, holding `children` (null and undefined left out). */
export const el = (tag, props = {}, ...children) => {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children.filter((c) => c !== null && c !== undefined));
  return node;
};
