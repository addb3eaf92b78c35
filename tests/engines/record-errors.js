// Loaded before the widgets in the engine tests' copy of the page: keeps every uncaught error,
// unhandled rejection and console.error in window.ch24Errors for the test to read.
window.ch24Errors = [];
window.addEventListener('error', (e) => window.ch24Errors.push(`error: ${e.message}`));
window.addEventListener('unhandledrejection', (e) => window.ch24Errors.push(`rejection: ${e.reason && e.reason.message || e.reason}`));
const consoleError = console.error.bind(console);
console.error = (...args) => {
  window.ch24Errors.push(`console.error: ${args.map(String).join(' ')}`);
  consoleError(...args);
};
