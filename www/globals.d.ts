// Globals of the pages, for the type check (tsconfig.json): the boot object index.html's inline
// script sets up before the modules load, and the debug handle the browser tests read.
interface Window {
  flexlabBoot?: any;
  flexlabDebug?: any;
}
