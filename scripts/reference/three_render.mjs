// Node driver for three_gltf.sh: serves three.js, the page, the model and the .hdr on 127.0.0.1 (an ephemeral port),
// opens the page in headless Chromium (SwiftShader WebGL) with puppeteer-core, and writes the canvas as a PNG.
//
//   node three_render.mjs MODEL.glb|.gltf OUT.png [--size WxH] [--camera ex,ey,ez:tx,ty,tz] [--fov DEG]
//        [--near N --far F] [--environment FILE.hdr|none] [--environment-intensity F] [--environment-rotation DEG]
//        [--background transparent|environment|R,G,B] [--tonemap none|aces|khronos-neutral] [--exposure F]
//        [--light dx,dy,dz:r,g,b:intensity]... [--raw-roughness] [--ao-specular] [--animation N --time T]
//        [--file-camera] [--sample-viewer]
//
// --sample-viewer: render with the Khronos glTF Sample Viewer's renderer (npm @khronosgroup/gltf-viewer 1.1.0,
// sv_page.mjs) instead of three.js: environment, camera, tone map, clip and background as given; --light is not
// available there (it draws only a file's own lights), nor are the three.js diagnostics.
//
// --raw-roughness (a diagnostic): no 0.045 minimum roughness and no geometric specular anti-aliasing in three.js.
// --ao-specular (a diagnostic): the occlusion map scales indirect specular by the occlusion (as Lucerna does).
//
// NODE_PATH-style lookup: the packages are found in $LUCERNA_THREE_MODULES (a node_modules folder).
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const here = path.dirname(fileURLToPath(import.meta.url));
const modules = process.env.LUCERNA_THREE_MODULES;
if (!modules) { console.error('three_render.mjs: set LUCERNA_THREE_MODULES'); process.exit(2); }
const require = createRequire(path.join(modules, 'x.js'));
const puppeteer = require('puppeteer-core');

function fail(msg) { console.error('three_render: ' + msg); process.exit(2); }
const vec3 = (s, what) => {
    const v = s.split(',').map(Number);
    if (v.length !== 3 || v.some((x) => !Number.isFinite(x))) fail(`${what}: expected x,y,z, got '${s}'`);
    return v;
};

const argv = process.argv.slice(2);
const pos = [];
const o = { width: 256, height: 256, eye: [0, 0, 4], target: [0, 0, 0], fov: 45, near: null, far: null,
            environment: null, environmentIntensity: 1, environmentRotation: 0, background: 'transparent',
            tonemap: 'khronos-neutral', exposure: 1, lights: [], rawRoughness: false, aoSpecular: false };
for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const next = () => { if (i + 1 >= argv.length) fail(`${a} needs a value`); return argv[++i]; };
    if (a === '--size') { const m = /^(\d+)x(\d+)$/.exec(next()); if (!m) fail('--size WxH'); o.width = +m[1]; o.height = +m[2]; }
    else if (a === '--camera') { const [e, t] = next().split(':'); o.eye = vec3(e, '--camera eye'); o.target = vec3(t ?? '', '--camera target'); }
    else if (a === '--fov') o.fov = +next();
    else if (a === '--near') o.near = +next();
    else if (a === '--far') o.far = +next();
    else if (a === '--environment') { const v = next(); o.environment = v === 'none' ? null : path.resolve(v); }
    else if (a === '--environment-intensity') o.environmentIntensity = +next();
    else if (a === '--environment-rotation') o.environmentRotation = +next();
    else if (a === '--background') { const v = next(); o.background = (v === 'transparent' || v === 'environment') ? v : vec3(v, '--background'); }
    else if (a === '--tonemap') { o.tonemap = next(); if (!['none', 'aces', 'khronos-neutral'].includes(o.tonemap)) fail('--tonemap none|aces|khronos-neutral'); }
    else if (a === '--exposure') o.exposure = +next();
    else if (a === '--animation') o.animation = +next();  // a clip index (AnimationMixer), posed at --time
    else if (a === '--time') o.time = +next();
    else if (a === '--file-camera') o.fileCamera = true;
    else if (a === '--sample-viewer') o.sampleViewer = true;  // the file's first camera (orthographic: ymag x aspect wide)
    else if (a === '--raw-roughness') o.rawRoughness = true;
    else if (a === '--ao-specular') o.aoSpecular = true;
    else if (a === '--light') {
        const [d, c, k] = next().split(':');
        o.lights.push({ direction: vec3(d, '--light direction'), color: vec3(c ?? '', '--light colour'), intensity: +(k ?? 1) });
    } else if (a.startsWith('--')) fail(`unknown option ${a}`);
    else pos.push(a);
}
if (pos.length !== 2) fail('usage: three_render.mjs MODEL OUT.png [options]');
const [model, out] = pos.map((p) => path.resolve(p));
if (!fs.existsSync(model)) fail(`${model}: not found`);
if (o.environment && !fs.existsSync(o.environment)) fail(`${o.environment}: not found`);
if (o.background === 'environment' && !o.environment) fail('--background environment needs --environment');
const envFile = o.environment;
o.modelUrl = '/model' + path.extname(model).toLowerCase();
o.environment = envFile !== null;

const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.html': 'text/html', '.png': 'image/png',
                '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.bin': 'application/octet-stream',
                '.gltf': 'model/gltf+json', '.glb': 'model/gltf-binary', '.hdr': 'application/octet-stream',
                '.wasm': 'application/wasm' };
const page_html = `<!doctype html><html><head><meta charset="utf-8"><style>body{margin:0;background:transparent}</style>
<script type="importmap">{"imports":{"three":"/three/build/three.module.js","three/addons/":"/three/examples/jsm/"}}</script>
</head><body><script type="module" src="/page.mjs"></script></body></html>`;

// A Radiance .hdr of black pixels (flat scanlines: RGBE 0,0,0,0).
function blackHdr(w, h) {
    const header = Buffer.from(`#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${h} +X ${w}\n`, 'latin1');
    return Buffer.concat([header, Buffer.alloc(4 * w * h)]);
}

function route(url) {
    const p = decodeURIComponent(url.split('?')[0]);
    if (p === '/' || p === '/index.html') return { body: page_html, type: 'text/html' };
    if (p === '/favicon.ico') return { body: '', type: 'image/x-icon' };
    if (p === '/page.mjs') return { file: path.join(here, o.sampleViewer ? 'sv_page.mjs' : 'three_page.mjs') };
    if (p === '/model' || p === '/model' + path.extname(model).toLowerCase())
        return { file: model, type: types[path.extname(model).toLowerCase()] };
    if (p.startsWith('/sv/')) return { file: path.join(modules, '@khronosgroup', 'gltf-viewer', 'dist', p.slice(4)) };
    if (p === '/environment.hdr' && envFile) return { file: envFile };
    // The Sample Viewer reads its environment's maps even with image-based lighting off (a TypeError without one),
    // so a run without --environment gives it a black 16 x 8 map, which it pre-filters in moments, and turns IBL off.
    if (p === '/environment.hdr' && o.sampleViewer) return { body: blackHdr(16, 8), type: 'application/octet-stream' };
    if (p.startsWith('/three/')) return { file: path.join(modules, 'three', p.slice(7)) };
    // anything else: a file next to the model (a .gltf's .bin and images)
    return { file: path.join(path.dirname(model), p.slice(1)) };
}

const server = http.createServer((req, res) => {
    const r = route(req.url);
    if (r.body !== undefined) { res.writeHead(200, { 'content-type': r.type }); res.end(r.body); return; }
    fs.readFile(r.file, (err, data) => {
        if (err) { res.writeHead(404); res.end(); console.error('three_render: 404 ' + req.url); return; }
        res.writeHead(200, { 'content-type': r.type ?? types[path.extname(r.file).toLowerCase()] ?? 'application/octet-stream' });
        res.end(data);
    });
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const port = server.address().port;

// REFERENCE_TIMEOUT_S (default 300): the Sample Viewer pre-filters the map on SwiftShader, minutes per picture, with
// the page's thread busy all along (so the DevTools protocol calls need the same patience).
const timeout = 1000 * Number(process.env.REFERENCE_TIMEOUT_S || 300);
const browser = await puppeteer.launch({
    protocolTimeout: timeout + 60000,
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
           '--disable-dev-shm-usage', `--window-size=${o.width},${o.height}`],
});
let code = 0;
try {
    const page = await browser.newPage();
    page.on('console', (m) => console.error(m.text()));
    page.on('pageerror', (e) => console.error('page error: ' + e.message));
    await page.goto(`http://127.0.0.1:${port}/?o=${encodeURIComponent(JSON.stringify(o))}`);
    await page.waitForFunction('window.__result || window.__error', { timeout, polling: 200 });
    const err = await page.evaluate(() => window.__error);
    if (err) { console.error('three_render: ' + err); code = 1; }
    else {
        const url = await page.evaluate(() => window.__result);
        fs.writeFileSync(out, Buffer.from(url.split(',')[1], 'base64'));
        console.error(`${out}: ${o.width}x${o.height} (${o.sampleViewer ? 'the Sample Viewer' : 'three.js'})`);
    }
} finally {
    await browser.close();
    server.close();
}
process.exit(code);
