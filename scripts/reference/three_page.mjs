// Runs inside headless Chromium (served by three_render.mjs): renders one glTF with three.js and leaves the picture
// as a PNG data URL in window.__result (or an error in window.__error). The options come in the page's query string
// as JSON (parameter "o"); see three_render.mjs for their meaning.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { HDRLoader } from 'three/addons/loaders/HDRLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

const o = JSON.parse(new URLSearchParams(location.search).get('o'));

function log(...args) { console.log('[three]', ...args); }

async function main() {
    // --raw-roughness (diagnostic): drop three.js's minimum roughness (0.045) and its geometric specular anti-aliasing
    // (roughness += the screen-space derivative of the geometric normal), so the material's roughness is the file's.
    if (o.rawRoughness) {
        const chunk = THREE.ShaderChunk.lights_physical_fragment;
        const patched = chunk.replace('material.roughness = max( roughnessFactor, 0.045 );', 'material.roughness = roughnessFactor;')
                             .replace('material.roughness += geometryRoughness;', '');
        if (patched === chunk) throw new Error('--raw-roughness: lights_physical_fragment has changed; patch not applied');
        THREE.ShaderChunk.lights_physical_fragment = patched;
    }
    // --ao-specular (diagnostic): the occlusion map darkens indirect specular by the occlusion itself (as Lucerna and
    // the Khronos Sample Viewer do) instead of three.js's specular occlusion (Lagarde's, from n.v and roughness).
    if (o.aoSpecular) {
        const chunk = THREE.ShaderChunk.aomap_fragment;
        const patched = chunk.replace('*= computeSpecularOcclusion( dotNV, ambientOcclusion, material.roughness );',
                                      '*= ambientOcclusion;');
        if (patched === chunk) throw new Error('--ao-specular: aomap_fragment has changed; patch not applied');
        THREE.ShaderChunk.aomap_fragment = patched;
    }

    const canvas = document.createElement('canvas');
    canvas.width = o.width;
    canvas.height = o.height;
    document.body.appendChild(canvas);
    const renderer = new THREE.WebGLRenderer({
        canvas, antialias: false, alpha: true, preserveDrawingBuffer: true, premultipliedAlpha: false,
    });
    renderer.setPixelRatio(1);
    renderer.setSize(o.width, o.height, false);
    renderer.outputColorSpace = THREE.SRGBColorSpace;
    renderer.toneMapping = { none: THREE.NoToneMapping, aces: THREE.ACESFilmicToneMapping,
                             'khronos-neutral': THREE.NeutralToneMapping }[o.tonemap];
    renderer.toneMappingExposure = o.exposure;
    const gl = renderer.getContext(), info = gl.getExtension('WEBGL_debug_renderer_info');
    log('three r' + THREE.REVISION, gl.getParameter(gl.VERSION), info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '');

    const scene = new THREE.Scene();
    // Compressed files (KHR_draco_mesh_compression, EXT_meshopt_compression) through three's own decoders;
    // KHR_mesh_quantization needs none.
    const draco = new DRACOLoader().setDecoderPath('/three/examples/jsm/libs/draco/gltf/');
    const gltf = await new GLTFLoader().setDRACOLoader(draco).setMeshoptDecoder(MeshoptDecoder).loadAsync('/model');
    scene.add(gltf.scene);
    if (o.animation !== undefined && gltf.animations[o.animation]) {  // the clip at --time (within its duration)
        const mixer = new THREE.AnimationMixer(gltf.scene);
        // Played once and held at its end: glTF samplers clamp, where three.js's default loop wraps t = duration to 0.
        const action = mixer.clipAction(gltf.animations[o.animation]);
        action.setLoop(THREE.LoopOnce);
        action.clampWhenFinished = true;
        action.play();
        mixer.setTime(o.time ?? 0);
        log('animation', gltf.animations[o.animation].name, 'at', o.time ?? 0);
    }
    scene.updateMatrixWorld(true);

    let envTexture = null;
    if (o.environment) {
        const hdr = await new HDRLoader().loadAsync('/environment.hdr');
        hdr.mapping = THREE.EquirectangularReflectionMapping;
        const pmrem = new THREE.PMREMGenerator(renderer);
        const target = pmrem.fromEquirectangular(hdr);
        pmrem.dispose();
        scene.environment = target.texture;
        scene.environmentIntensity = o.environmentIntensity;
        scene.environmentRotation = new THREE.Euler(0, THREE.MathUtils.degToRad(o.environmentRotation), 0);
        envTexture = hdr;
        log('environment', hdr.image.width + 'x' + hdr.image.height, 'flipY', hdr.flipY);
    }
    for (const l of o.lights) {
        const light = new THREE.DirectionalLight(new THREE.Color().setRGB(...l.color, THREE.LinearSRGBColorSpace),
                                                 l.intensity);
        light.position.set(...l.direction);  // towards the light, as Lucerna's scene files
        light.target.position.set(0, 0, 0);
        scene.add(light);
        scene.add(light.target);
    }

    // Lucerna's explicit camera: near = max(reach / 1000, 1e-3), far = 1.5 reach, where reach = |eye - target| +
    // 2 bounds radius + |bounds centre - target| (src/scene/scene.cpp, parse_camera).
    const eye = new THREE.Vector3(...o.eye), target = new THREE.Vector3(...o.target);
    const box = new THREE.Box3().setFromObject(gltf.scene);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = 0.5 * box.getSize(new THREE.Vector3()).length();
    const reach = eye.distanceTo(target) + 2 * radius + centre.distanceTo(target);
    const near = o.near ?? Math.max(reach * 1e-3, 1e-3), far = o.far ?? reach * 1.5;
    let camera = new THREE.PerspectiveCamera(o.fov, o.width / o.height, near, far);
    camera.position.copy(eye);
    camera.up.set(0, 1, 0);
    camera.lookAt(target);
    if (o.fileCamera && gltf.cameras.length) {
        // As Lucerna draws a file's camera: an orthographic one is ymag high and ymag x the picture's aspect wide.
        camera = gltf.cameras[0];
        if (camera.isOrthographicCamera) {
            const h = camera.top, a = o.width / o.height;
            camera.left = -h * a; camera.right = h * a;
        } else {
            camera.aspect = o.width / o.height;
        }
        camera.updateProjectionMatrix();
        log('file camera', camera.type);
    }
    log('bounds', box.min.toArray().join(','), box.max.toArray().join(','), 'near', near, 'far', far);

    if (o.background === 'transparent') {
        renderer.setClearColor(0x000000, 0);
    } else if (o.background === 'environment') {
        scene.background = envTexture;
        scene.backgroundRotation = new THREE.Euler(0, THREE.MathUtils.degToRad(o.environmentRotation), 0);
        scene.backgroundIntensity = o.environmentIntensity;
    } else {
        renderer.setClearColor(new THREE.Color().setRGB(...o.background, THREE.SRGBColorSpace), 1);
    }

    let materials = new Set();
    gltf.scene.traverse((n) => { if (n.isMesh) (Array.isArray(n.material) ? n.material : [n.material]).forEach((m) => materials.add(m.type)); });
    log('materials', [...materials].join(','));

    renderer.render(scene, camera);
    renderer.getContext().finish();
    window.__result = canvas.toDataURL('image/png');
}

main().catch((e) => { window.__error = String(e && e.stack ? e.stack : e); });
