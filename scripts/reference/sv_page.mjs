// Runs inside headless Chromium (served by three_render.mjs --sample-viewer): renders one glTF with the Khronos glTF
// Sample Viewer's renderer (npm @khronosgroup/gltf-viewer, a bundled ES module) and leaves the picture as a PNG data
// URL in window.__result (or an error in window.__error). Options as for three_page.mjs; see three_render.mjs.
import { GltfView, GltfState } from '/sv/gltf-viewer.module.js';

const o = JSON.parse(new URLSearchParams(location.search).get('o'));
function log(...args) { console.log('[sample-viewer]', ...args); }
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const normalize = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };

// The Sample Viewer's own front end turns the environment by 90 degrees by default; at 0 its orientation is ours and
// three.js's, and it turns the other way: environmentRotation = -ours (the mirror sphere at 0 and 90 degrees: 100%
// and 99.99% of pixels within 8/255; +90 gave 71.8%).
const ROTATION_OFFSET = 0;

// Loads a classic (non-module) script, whose globals the renderer expects.
function classic_script(src) {
    return new Promise((ok, fail) => {
        const script = document.createElement('script');
        script.src = src;
        script.onload = ok;
        script.onerror = () => fail(new Error(src + ' did not load'));
        document.head.appendChild(script);
    });
}

async function main() {
    const canvas = document.createElement('canvas');
    canvas.width = o.width;
    canvas.height = o.height;
    document.body.appendChild(canvas);
    const gl = canvas.getContext('webgl2', { alpha: true, antialias: false, preserveDrawingBuffer: true,
                                             premultipliedAlpha: false });
    if (!gl) throw new Error('no WebGL 2 context');
    log(gl.getParameter(gl.VERSION), gl.getParameter(gl.RENDERER));
    // The KTX2 decoder is a classic script defining LIBKTX; the renderer expects it global.
    await classic_script('/sv/libs/libktx.js');
    const view = new GltfView(gl);
    const state = view.createState();
    // The npm package ships no Draco decoder: three's (the same Google decoder, a classic script defining
    // DracoDecoderModule) is given to it.
    await classic_script('/three/examples/jsm/libs/draco/draco_decoder.js');
    const loader = view.createResourceLoader(DracoDecoderModule, undefined, '/sv/libs/');
    state.gltf = await loader.loadGltf(o.modelUrl);
    state.sceneIndex = state.gltf.scene ?? 0;
    const p = state.renderingParameters;
    p.toneMap = { none: GltfState.ToneMaps.NONE, aces: GltfState.ToneMaps.ACES_HILL_EXPOSURE_BOOST,
                  'khronos-neutral': GltfState.ToneMaps.KHR_PBR_NEUTRAL }[o.tonemap];
    p.exposure = o.exposure;
    p.clearColor = o.background === 'transparent' ? [0, 0, 0, 0]
                 : Array.isArray(o.background) ? [...o.background.map((c) => Math.round(255 * c)), 255] : [0, 0, 0, 255];
    p.renderEnvironmentMap = o.background === 'environment';
    p.blurEnvironmentMap = false;
    // The sheen albedo table ships with the viewer's web front end, not the npm package; no material here uses
    // KHR_materials_sheen, so a 1 x 1 white PNG stands in for it. Without --environment the driver serves a black
    // map: the renderer reads an environment's maps even with IBL off.
    const white = 'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8/5+hHgAHggJ/PchI7wAAAABJRU5ErkJggg==';
    state.environment = await loader.loadEnvironment('/environment.hdr', { lut_sheen_E_file: white });
    if (o.environment) {
        p.useIBL = true;
        p.iblIntensity = o.environmentIntensity;
        p.environmentRotation = ROTATION_OFFSET - o.environmentRotation;  // it turns the other way
    } else {
        p.useIBL = false;
        p.useDirectionalLightsWithDisabledIBL = false;
    }
    if (o.animation !== undefined) {
        state.animationIndices = [o.animation];
        state.animationTimer.fixedTime = o.time ?? 0;
        state.animationTimer.unpause();
        log('animation', o.animation, 'at', o.time ?? 0);
    } else {
        state.animationIndices = [];
    }
    if (o.fileCamera) {
        state.cameraIndex = 0;
    } else {
        state.cameraIndex = undefined;
        state.userCamera.resetView(state.gltf, state.sceneIndex);  // the scene's extents, for the clip planes
        state.userCamera.setVerticalFoV(o.fov * Math.PI / 180);
        // UserCamera.lookAt stores gl-matrix's view matrix as the camera's transform (its inverse is meant), so
        // the camera world matrix is written here: columns right, up, back, eye.
        const e = o.eye, t = o.target;
        const f = normalize([t[0] - e[0], t[1] - e[1], t[2] - e[2]]);
        const r = normalize(cross(f, [0, 1, 0])), u = cross(r, f);
        state.userCamera.transform = new Float32Array([r[0], r[1], r[2], 0, u[0], u[1], u[2], 0,
                                                       -f[0], -f[1], -f[2], 0, e[0], e[1], e[2], 1]);
        const d = Math.hypot(t[0] - e[0], t[1] - e[1], t[2] - e[2]);
        state.userCamera.distance = d;
        state.userCamera.fitCameraPlanesToExtents(state.userCamera.sceneExtents.min, state.userCamera.sceneExtents.max);
    }
    // A few frames: the first ones may still be compiling shaders or uploading images.
    for (let i = 0; i < 6; ++i) {
        view.renderFrame(state, o.width, o.height);
        await new Promise((ok) => requestAnimationFrame(ok));
    }
    view.renderFrame(state, o.width, o.height);
    gl.finish();
    log('nodes', state.gltf.nodes?.length, 'gl error', gl.getError());
    window.__result = canvas.toDataURL('image/png');
}

main().catch((e) => { window.__error = String(e && e.stack ? e.stack : e); });
