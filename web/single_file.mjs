// Builds vibropiston.html, the page in one file that opens from disk (file://): the served
// folder's index.html with its style sheets inlined, and its ES modules (the page's, the chart
// library, and the engine built with -sSINGLE_FILE, the .wasm inside it as base64) carried as
// text and loaded from blob: URLs, each module's imports pointed at the others' (a page opened
// from disk may not import files beside it). No dependencies beyond node.
//   node web/single_file.mjs SITE_DIR SINGLE_ENGINE_JS OUT_HTML
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';

const [site, engine, out] = process.argv.slice(2);
if (!site || !engine || !out) {
  console.error('usage: node web/single_file.mjs SITE_DIR SINGLE_ENGINE_JS OUT_HTML');
  process.exit(2);
}
const read = (file) => readFileSync(file, 'utf8');

// The modules in the order they can be built (each only imports earlier ones).
const modules = [
  ['./uPlot.esm.js', read(path.join(site, 'uPlot.esm.js'))],
  ['./vibropiston.js', read(engine)],
  ['./strings_en.js', read(path.join(site, 'strings_en.js'))],
  ['./strings_es.js', read(path.join(site, 'strings_es.js'))],
  ['./i18n.js', read(path.join(site, 'i18n.js'))],
  ['./url_state.js', read(path.join(site, 'url_state.js'))],
  ['./charts.js', read(path.join(site, 'charts.js'))],
  ['./class_data.js', read(path.join(site, 'class_data.js'))],
  ['./lesson_panel.js', read(path.join(site, 'lesson_panel.js'))],
  ['./describe.js', read(path.join(site, 'describe.js'))],
  ['./readouts_panel.js', read(path.join(site, 'readouts_panel.js'))],
  ['./worksheet.js', read(path.join(site, 'worksheet.js'))],
  ['./app.js', read(path.join(site, 'app.js'))],
];
for (const [name, text] of modules) {
  for (const m of text.matchAll(/\bfrom\s+['"]([^'"]+)['"]/g))
    if (!modules.some(([other]) => other === m[1])) throw new Error(`${name} imports ${m[1]}, which the single file lacks`);
}

// JSON with "</" escaped, so that no text closes the script element early.
const json = (value) => JSON.stringify(value).replace(/<\//g, '<\\/');

const loader = `
// The page's modules, as text; each becomes a blob: URL with its imports pointing at the
// earlier ones' (vibropiston.html is made by web/single_file.mjs: do not edit by hand).
(() => {
  const modules = ${json(modules)};
  const urls = {};
  for (const [name, text] of modules) {
    const linked = text.replace(/(\\bfrom\\s+)(['"])([^'"]+)\\2/g, (all, from, quote, spec) =>
      urls[spec] ? from + quote + urls[spec] + quote : all);
    urls[name] = URL.createObjectURL(new Blob([linked], { type: 'text/javascript' }));
  }
  import(urls['./app.js']).catch((e) => {
    const message = document.getElementById('message');
    message.textContent = 'The page could not start: ' + e;
    message.hidden = false;
  });
})();
`;

let html = read(path.join(site, 'index.html'));
const inline = (pattern, replacement) => {
  if (!pattern.test(html)) throw new Error(`index.html has no ${pattern}`);
  html = html.replace(pattern, replacement);
};
for (const sheet of ['uPlot.min.css', 'style.css'])
  inline(new RegExp(`<link rel="stylesheet" href="${sheet.replace('.', '\\.')}">`),
         () => `<style>\n${read(path.join(site, sheet))}\n</style>`);
// The served folder's note for a page opened from disk does not belong in the one file.
inline(/<script id="served-only">[\s\S]*?<\/script>\n?/, '');
inline(/<script type="module" src="app\.js"><\/script>/, () => `<script>${loader}</script>`);
writeFileSync(out, html);
console.log(`${out}: ${(Buffer.byteLength(html) / 1e6).toFixed(2)} MB`);
