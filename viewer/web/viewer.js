/* ompl_manip viewer: draws window.OMPL_MANIP_VIEW (scene.js, written by tools/Viewer.cpp) with three.js.
 *
 * Links are groups placed at their world pose of the current frame; their collision geometry,
 * gripper/handle frames (axes) and contact polygons (outlines) are children. The path plays on
 * load, looping (about 30 frames per second at speed 1; start and goal alone, one per second). URL parameters: ?frame=K shows frame K,
 * paused (snapshots); ?test=1 runs the test hook and writes its JSON into <pre id="test-result">.
 * window.omplManipViewer is the hook: frame count, setFrame(k), worldPosition(name) of a link or
 * marker, nonBackgroundPixels().
 */
(function () {
  'use strict';
  const errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });
  const data = window.OMPL_MANIP_VIEW;
  const params = new URLSearchParams(window.location.search);
  const container = document.getElementById('view');
  const info = document.getElementById('info');
  const background = 0xf4f4f4;

  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(background);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 0.8));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
  camera.up.set(0, 0, 1);

  // Colours by model, in order.
  const palette = [0x4f7cac, 0xc0853f, 0x7a9e5a, 0xa55c8a, 0x5aa3a3, 0x9a8f5a, 0x8c6bb1];
  const models = [];
  function colourOf(model) {
    let i = models.indexOf(model);
    if (i < 0) { models.push(model); i = models.length - 1; }
    return palette[i % palette.length];
  }
  function place(object, p) {
    object.position.set(p[0], p[1], p[2]);
    object.quaternion.set(p[3], p[4], p[5], p[6]);
  }

  const linkGroups = [];
  const byName = {};
  data.links.forEach(function (link) {
    const group = new THREE.Group();
    group.name = link.name;
    const material = new THREE.MeshLambertMaterial({color: colourOf(link.model)});
    link.geometries.forEach(function (g) {
      let geometry = null;
      if (g.type === 'box') geometry = new THREE.BoxGeometry(g.size[0], g.size[1], g.size[2]);
      else if (g.type === 'sphere') geometry = new THREE.SphereGeometry(g.radius, 24, 16);
      else if (g.type === 'cylinder') {
        geometry = new THREE.CylinderGeometry(g.radius, g.radius, g.length, 24);
        geometry.rotateX(Math.PI / 2);  // URDF cylinders lie along z, three.js's along y
      } else if (g.type === 'mesh') {
        geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.Float32BufferAttribute(g.vertices, 3));
        geometry.setIndex(g.triangles);
        geometry.computeVertexNormals();
      }
      if (!geometry) return;
      const mesh = new THREE.Mesh(geometry, material);
      mesh.userData.kind = g.type;
      place(mesh, g.origin);
      group.add(mesh);
    });
    scene.add(group);
    linkGroups.push(group);
    byName[link.name] = group;
  });

  const frameMarkers = [], contactMarkers = [];
  data.markers.forEach(function (m) {
    const parent = linkGroups[m.link];
    if (!parent) return;
    let object;
    if (m.kind === 'contact') {
      const points = [];
      for (let i = 0; i < m.vertices.length; i += 3) points.push(new THREE.Vector3(m.vertices[i], m.vertices[i + 1], m.vertices[i + 2]));
      object = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({color: 0xd02020}));
      contactMarkers.push(object);
    } else {
      object = new THREE.AxesHelper(m.kind === 'gripper' ? 0.08 : 0.05);
      place(object, m.pose);
      frameMarkers.push(object);
    }
    object.name = m.name;
    parent.add(object);
    byName[m.name] = object;
  });

  const frames = data.frames;
  function setFrame(k) {
    const f = frames[Math.max(0, Math.min(frames.length - 1, k))];
    for (let l = 0; l < linkGroups.length; ++l) place(linkGroups[l], f.poses[l]);
    scene.updateMatrixWorld(true);
    info.textContent = 'frame ' + k + ' / ' + (frames.length - 1) + '   segment ' + f.segment + '   transition: ' +
      (f.transition || '-') + '   state: ' + (f.state || '-');
  }

  // The camera orbits the world's bounding box centre: drag to turn, wheel to zoom.
  const box = new THREE.Box3();
  setFrame(0);
  box.setFromObject(scene);
  const target = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
  let radius = box.isEmpty() ? 3 : Math.max(0.5, 1.15 * box.getSize(new THREE.Vector3()).length());
  let azimuth = -0.9, elevation = 0.45;
  function placeCamera() {
    camera.position.set(target.x + radius * Math.cos(elevation) * Math.cos(azimuth),
                        target.y + radius * Math.cos(elevation) * Math.sin(azimuth),
                        target.z + radius * Math.sin(elevation));
    camera.lookAt(target);
  }
  let dragging = null;
  renderer.domElement.addEventListener('pointerdown', function (e) { dragging = {x: e.clientX, y: e.clientY}; });
  window.addEventListener('pointerup', function () { dragging = null; });
  window.addEventListener('pointermove', function (e) {
    if (!dragging) return;
    azimuth -= (e.clientX - dragging.x) * 0.01;
    elevation = Math.max(-1.5, Math.min(1.5, elevation + (e.clientY - dragging.y) * 0.01));
    dragging = {x: e.clientX, y: e.clientY};
  });
  renderer.domElement.addEventListener('wheel', function (e) {
    radius = Math.max(0.1, radius * Math.exp(e.deltaY * 0.001));
    e.preventDefault();
  }, {passive: false});

  function resize() {
    const w = Math.max(1, container.clientWidth), h = Math.max(1, container.clientHeight);
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);

  // Controls.
  const slider = document.getElementById('slider');
  const playButton = document.getElementById('play');
  const speed = document.getElementById('speed');
  slider.max = String(frames.length - 1);
  let playing = !params.has('frame') && !params.has('test');
  let position = params.has('frame') ? Number(params.get('frame')) : 0;
  playButton.textContent = playing ? 'pause' : 'play';
  playButton.addEventListener('click', function () { playing = !playing; playButton.textContent = playing ? 'pause' : 'play'; });
  slider.addEventListener('input', function () { position = Number(slider.value); });
  document.getElementById('frames').addEventListener('change', function (e) {
    frameMarkers.forEach(function (m) { m.visible = e.target.checked; });
  });
  document.getElementById('contacts').addEventListener('change', function (e) {
    contactMarkers.forEach(function (m) { m.visible = e.target.checked; });
  });

  function draw() {
    const k = Math.floor(position) % frames.length;
    slider.value = String(k);
    setFrame(k);
    placeCamera();
    renderer.render(scene, camera);
  }
  let last = null;
  function tick(now) {
    // A path: about 30 frames per second at speed 1; a few frames (start and goal): one per second.
    const rate = frames.length <= 10 ? 0.001 : 0.03;
    if (last !== null && playing) position = (position + (now - last) * rate * Number(speed.value)) % frames.length;
    last = now;
    draw();
    window.requestAnimationFrame(tick);
  }

  function nonBackgroundPixels() {
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const r = (background >> 16) & 255, g = (background >> 8) & 255, b = background & 255;
    let count = 0;
    for (let i = 0; i < px.length; i += 4)
      if (Math.abs(px[i] - r) + Math.abs(px[i + 1] - g) + Math.abs(px[i + 2] - b) > 30) ++count;
    return {count: count, pixels: px};
  }
  function worldPosition(name) {
    const o = byName[name];
    if (!o) return null;
    const v = o.getWorldPosition(new THREE.Vector3());
    return [v.x, v.y, v.z];
  }
  window.omplManipViewer = {
    frameCount: frames.length,
    setFrame: function (k) { position = k; draw(); },
    worldPosition: worldPosition,
    nonBackgroundPixels: function () { return nonBackgroundPixels().count; },
    markers: data.markers.map(function (m) { return {kind: m.kind, name: m.name}; }),
    meshes: function () {
      let n = 0;
      scene.traverse(function (o) { if (o.isMesh && o.userData.kind === 'mesh') ++n; });
      return n;
    }
  };

  resize();
  draw();
  const loadMs = performance.now();
  if (params.has('strip')) {
    // N frames side by side in one picture (README strips): one viewport each.
    document.getElementById('bar').style.display = 'none';
    container.style.bottom = '0';
    resize();
    const n = Math.max(1, Number(params.get('strip')));
    const drawStrip = function () {
      const w = container.clientWidth, h = container.clientHeight;
      renderer.setScissorTest(true);
      camera.aspect = (w / n) / h;
      camera.updateProjectionMatrix();
      for (let i = 0; i < n; ++i) {
        const k = n === 1 ? 0 : Math.round(i * (frames.length - 1) / (n - 1));
        setFrame(k);
        placeCamera();
        const x = Math.floor(i * w / n), width = Math.floor((i + 1) * w / n) - x;
        renderer.setViewport(x, 0, width, h);
        renderer.setScissor(x, 0, width, h);
        renderer.render(scene, camera);
      }
      window.requestAnimationFrame(drawStrip);
    };
    window.requestAnimationFrame(drawStrip);
  } else if (params.has('test')) {
    // The test hook: first and last frames drawn and compared; in a grasp segment, a held handle
    // stays on its gripper while the gripper moves.
    const result = {frames: frames.length, errors: errors};
    window.omplManipViewer.setFrame(0);
    const first = nonBackgroundPixels();
    window.omplManipViewer.setFrame(frames.length - 1);
    const lastFrame = nonBackgroundPixels();
    let differing = 0;
    for (let i = 0; i < first.pixels.length; i += 4)
      if (Math.abs(first.pixels[i] - lastFrame.pixels[i]) + Math.abs(first.pixels[i + 1] - lastFrame.pixels[i + 1]) +
          Math.abs(first.pixels[i + 2] - lastFrame.pixels[i + 2]) > 30) ++differing;
    result.firstNonBackground = first.count;
    result.lastNonBackground = lastFrame.count;
    result.differingPixels = differing;
    result.meshes = window.omplManipViewer.meshes();
    result.loadMs = loadMs;
    // The meshes alone: drawn (pixels of their own).
    const shown = [];
    scene.traverse(function (o) { if (o.isMesh || o.isLine || o.type === 'AxesHelper') { shown.push([o, o.visible]); o.visible = o.isMesh && o.userData.kind === 'mesh'; } });
    window.omplManipViewer.setFrame(0);
    result.meshPixels = nonBackgroundPixels().count;
    shown.forEach(function (e) { e[0].visible = e[1]; });
    // Grasp frames: the state names a grasp "g > h"; the two farthest-apart frames of one such run.
    const grippers = data.markers.filter(function (m) { return m.kind === 'gripper'; }).map(function (m) { return m.name; });
    const handles = data.markers.filter(function (m) { return m.kind === 'handle'; }).map(function (m) { return m.name; });
    let best = null;
    for (let k = 0; k < frames.length; ++k) {
      const s = frames[k].state || '';
      const at = s.indexOf(' > ');
      if (at < 0 || s.indexOf('|') >= 0) continue;
      const gripper = s.substring(0, at).trim(), handle = s.substring(at + 3).split(/[ ,@]/)[0].trim();
      if (grippers.indexOf(gripper) < 0 || handles.indexOf(handle) < 0) continue;
      if (!best || best.state !== s) { if (!best) best = {state: s, gripper: gripper, handle: handle, from: k, to: k}; }
      if (best.state === s) best.to = k;
    }
    if (best && best.to > best.from) {
      const measure = function (k) {
        window.omplManipViewer.setFrame(k);
        return {g: worldPosition(best.gripper), h: worldPosition(best.handle)};
      };
      const a = measure(best.from), b = measure(best.to);
      const dist = function (p, q) { return Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]); };
      result.grasp = {state: best.state, fromFrame: best.from, toFrame: best.to,
                      gripperMoved: dist(a.g, b.g), handleMoved: dist(a.h, b.h),
                      handleToGripperFirst: dist(a.g, a.h), handleToGripperLast: dist(b.g, b.h)};
    }
    document.getElementById('test-result').textContent = JSON.stringify(result);
  } else {
    window.requestAnimationFrame(tick);
  }
})();
