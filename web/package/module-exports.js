// The ES-module entry of the npm package fieldstar-view: the element script above, then these
// exports. Importing it defines <fieldstar-view> (once: a second import, or the classic
// fieldstar-embed.js loaded as well, finds it defined and leaves it).
const FieldstarView = typeof window !== 'undefined' && window.customElements
  ? window.customElements.get('fieldstar-view') : undefined;
/** The version of this build (the CMake project version; the package's version). */
const version = '@FIELDSTAR_VERSION@';
export { FieldstarView, version };
export default FieldstarView;
