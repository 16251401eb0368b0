// report.html's style, inline: laid out for a 1366×768 laptop screen (the summary in the first
// screen, the class table scrolling in the second with its header kept), and printable (the
// table at full length, the controls and the enlarged view left out).

export const REPORT_CSS = `
* { box-sizing: border-box; }
body { font: 14px/1.4 system-ui, sans-serif; margin: 0; padding: .8rem 1.2rem 2rem; color: #222; background: #fafafa; }
h1 { font-size: 1.35rem; margin: 0 0 .2rem; } h2 { font-size: 1.15rem; margin: 1.2rem 0 .4rem; }
h3 { font-size: .95rem; margin: .6rem 0 .3rem; }
article { content-visibility: auto; contain-intrinsic-size: auto 1500px; }
article h2 { border-top: 2px solid #888; padding-top: .6rem; margin-top: 1.8rem; } h2.part { font-size: 1.3rem; }
.file { font-weight: 400; color: #666; font-size: .85rem; }
table { border-collapse: collapse; background: #fff; }
th, td { border: 1px solid #ccc; padding: .2rem .45rem; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.note { color: #666; font-size: 12px; margin: .2rem 0; }
.pass { color: #176a2c; font-weight: 600; } .fail { color: #a1161b; font-weight: 600; }
.trouble { color: #8a5a00; font-weight: 600; background: #fff6d5; }
.warn { background: #fff6d5; border-left: 4px solid #d6a300; padding: .3rem .6rem; margin: .2rem 0; }
.rejected { background: #fde2e2; border-left: 4px solid #a1161b; padding: .3rem .6rem; }
.diagnosis { background: #eef3ff; border-left: 4px solid #3a5bd9; padding: .3rem .6rem; margin: .3rem 0; }
pre { background: #272822; color: #f8f8f2; padding: .5rem; overflow-x: auto; font-size: 12px; margin: .3rem 0; }
pre.text { background: #fff; color: #222; border: 1px solid #ddd; white-space: pre-wrap; font: 13px/1.4 system-ui, sans-serif; }
.summary .grid { display: grid; grid-template-columns: auto minmax(0, 1.2fr) minmax(0, 1fr); gap: 1rem; align-items: start; }
.summary .grid > div { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: .3rem .7rem .5rem; }
.histogram text { font-size: 11px; fill: #333; }
.rates { border: 0; } .rates th, .rates td { border: 0; padding: .15rem .2rem; }
.rate { display: inline-block; padding: 0 .35rem; margin: 1px 0; border-radius: 4px; font-size: 12px; white-space: nowrap; }
.rate b { font-weight: 600; } .r-good { background: #dcf3e2; } .r-mid { background: #fff0c2; } .r-bad { background: #fde2e2; }
.mistakes-box { max-height: 68vh; overflow-y: auto; }
.mistakes { font-size: 12px; width: 100%; } .mistakes td { padding: .1rem .3rem; } .mistakes a { margin-right: .25rem; white-space: nowrap; }
.controls { margin: .2rem 0 .4rem; display: flex; gap: 1rem; align-items: center; }
.controls input { font: inherit; padding: .15rem .4rem; width: 18rem; }
.table-box { max-height: calc(100vh - 7rem); overflow-y: auto; border: 1px solid #ccc; width: max-content; max-width: 100%; }
#class-table { font-size: 13px; } #class-table thead th { position: sticky; top: 0; background: #eee; z-index: 1; padding: 0; }
#class-table th button { font: inherit; font-weight: 600; border: 0; background: none; padding: .3rem .5rem; cursor: pointer; width: 100%; text-align: left; }
#class-table th button:focus-visible { outline: 2px solid #3a5bd9; outline-offset: -2px; }
#class-table th[aria-sort='ascending'] .arrow::after { content: ' ▲'; } #class-table th[aria-sort='descending'] .arrow::after { content: ' ▼'; }
#class-table td { padding: .12rem .45rem; } .s-full { background: #dcf3e2; } .s-mid { background: #fff6d5; } .s-low { background: #fde2e2; }
table.scenes { margin: .3rem 0; }
button.zoom.show { display: inline; cursor: pointer; color: #1a4fb5; text-decoration: underline; }
button.zoom { display: flex; gap: .3rem; border: 0; padding: 0; background: none; cursor: zoom-in; font: inherit; }
figure { margin: 0; text-align: center; font-size: 11px; color: #555; }
button.zoom img, button.zoom .missing, figure img, .missing { width: 128px; height: 128px; image-rendering: pixelated; border: 1px solid #bbb; background: #707080; display: block; }
.missing { display: flex; align-items: center; justify-content: center; border-style: dashed; background: #eee; color: #999; }
a.open { font-size: 12px; margin-left: .3rem; white-space: nowrap; }
details { margin: .3rem 0; } summary { cursor: pointer; color: #334; }
dialog { border: 1px solid #888; border-radius: 8px; padding: .6rem 1rem 1rem; max-width: 96vw; }
dialog::backdrop { background: rgb(0 0 0 / 0.6); }
dialog h2 { margin: 0 0 .5rem; font-size: 1rem; } dialog .big { display: flex; gap: .6rem; }
dialog .big img, dialog .big .missing { width: min(384px, 30vw); height: min(384px, 30vw); }
dialog .close { position: absolute; top: .4rem; right: .6rem; font: inherit; }
@media print {
  body { background: #fff; padding: 0; } .controls, dialog, a.open { display: none; }
  .table-box, .mistakes-box { max-height: none; overflow: visible; }
  article { break-before: page; } tr, figure { break-inside: avoid; }
}
`;
