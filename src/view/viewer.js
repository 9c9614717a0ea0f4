// kuka-kdl view: the page's viewer (docs/view.md). Reads window.KUKA_SCENE (written by
// kuka_kdl::view::sceneJson), window.KUKA_MESH_DATA (each mesh file once, base64) and window.KUKA_MESHES
// (mesh name -> index in KUKA_MESH_DATA), draws the cell with three.js
// and exposes its state as window.kukaView for tests.
(function () {
  'use strict';
  var kv = window.kukaView = window.kukaView || { errors: [] };
  kv.ready = false;
  var S = window.KUKA_SCENE;
  var DEG = 180 / Math.PI;

  // ---------------------------------------------------------------- KDL arithmetic
  // A frame is a row-major 3x4 array [R00 R01 R02 px R10 R11 R12 py R20 R21 R22 pz], as in the scene.
  var IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];

  // KDL's Frame * Frame: M = Ma·Mb, p = Ma·pb + pa, summed in KDL's order.
  function mul(a, b) {
    var r = new Array(12);
    for (var i = 0; i < 3; i++) {
      var k = 4 * i;
      for (var j = 0; j < 3; j++) r[k + j] = a[k] * b[j] + a[k + 1] * b[4 + j] + a[k + 2] * b[8 + j];
      r[k + 3] = a[k] * b[3] + a[k + 1] * b[7] + a[k + 2] * b[11] + a[k + 3];
    }
    return r;
  }

  function inverse(f) {
    var r = [f[0], f[4], f[8], 0, f[1], f[5], f[9], 0, f[2], f[6], f[10], 0];
    for (var i = 0; i < 3; i++) r[4 * i + 3] = -(r[4 * i] * f[3] + r[4 * i + 1] * f[7] + r[4 * i + 2] * f[11]);
    return r;
  }

  // KDL::Rotation::Rot2(axis, angle) for a unit axis, term by term as KDL writes it.
  function rot2(v, angle) {
    var ct = Math.cos(angle), st = Math.sin(angle), vt = 1 - ct;
    var vt0 = vt * v[0], vt1 = vt * v[1], vt2 = vt * v[2];
    var st0 = v[0] * st, st1 = v[1] * st, st2 = v[2] * st;
    var vt01 = vt0 * v[1], vt02 = vt0 * v[2], vt12 = vt1 * v[2];
    return [ct + vt0 * v[0], -st2 + vt01, st1 + vt02,
            st2 + vt01, ct + vt1 * v[1], -st0 + vt12,
            -st1 + vt02, st0 + vt12, ct + vt2 * v[2]];
  }

  // KDL::Joint::pose(q): RotAxis Frame(Rot2(axis, scale·q + offset), origin), TransAxis
  // Frame(origin + axis·(scale·q + offset)), None the identity.
  function jointPose(j, q) {
    var a = j.scale * q + j.offset, o = j.origin, x = j.axis;
    if (j.type === 'rot') {
      var R = rot2(x, a);
      return [R[0], R[1], R[2], o[0], R[3], R[4], R[5], o[1], R[6], R[7], R[8], o[2]];
    }
    if (j.type === 'trans') return [1, 0, 0, o[0] + x[0] * a, 0, 1, 0, o[1] + x[1] * a, 0, 0, 1, o[2] + x[2] * a];
    return IDENTITY.slice();
  }

  function segmentPose(s, q) { return mul(jointPose(s.joint, q), s.f_tip); }

  // KDL::ChainFkSolverPos_recursive: T = T·segment.pose(q_j), q_j consumed by movable segments only.
  function chainFk(q) {
    var T = IDENTITY.slice(), j = 0;
    S.chain.forEach(function (s) {
      var movable = s.joint.type !== 'none';
      T = mul(T, segmentPose(s, movable ? q[j] : 0));
      if (movable) j++;
    });
    return T;
  }

  // conventions::toKukaXyzAbc: mm and deg, R = Rz(A)·Ry(B)·Rx(C), A and C in (−180, 180].
  function xyzabc(f) {
    var halfOpen = function (d) { return d <= -180 ? d + 360 : d; };
    var r00 = f[0], r01 = f[1], r10 = f[4], r11 = f[5], r20 = f[8], r21 = f[9], r22 = f[10];
    var cb = Math.hypot(r00, r10), a, b, c;
    if (cb > 1e-12) {
      a = Math.atan2(r10, r00); b = Math.atan2(-r20, cb); c = Math.atan2(r21, r22);
    } else {
      a = 0;
      b = r20 < 0 ? Math.PI / 2 : -Math.PI / 2;
      c = r20 < 0 ? Math.atan2(r01, r11) : Math.atan2(-r01, r11);
    }
    var k = 180.0 / Math.PI;
    return { x: f[3] * 1000, y: f[7] * 1000, z: f[11] * 1000, a: halfOpen(a * k), b: b * k, c: halfOpen(c * k) };
  }

  // Status (conventions::kukaStatus) from the OPW constants: bit 0 the wrist centre behind A1 (x < 0 in
  // the A1 frame), bit 1 A3 at or above its stretched angle, bit 2 A5 < 0. Turn: bit i when A(i+1) < 0.
  function statusTurn(q) {
    var turn = null, status = null;
    if (q.length >= 6) {
      turn = 0;
      for (var i = 0; i < 6; i++) if (q[i] < 0) turn |= 1 << i;
    }
    var m = S.opw;
    if (m && q.length === 6) {
      var t2 = m.sign[1] * q[1] + m.offset[1], t3 = m.sign[2] * q[2] + m.offset[2];
      var wx = m.a1 + m.c2 * Math.cos(t2) + m.c3 * Math.cos(t2 + t3) - m.a2 * Math.sin(t2 + t3);
      status = (wx < 0 ? 1 : 0) | (q[2] >= m.q3_stretched ? 2 : 0) | (q[4] < 0 ? 4 : 0);
    }
    return { status: status, turn: turn };
  }

  kv.fk = function (q) {
    var f = chainFk(q), st = statusTurn(q);
    return { frame: f, xyzabc: xyzabc(f), status: st.status, turn: st.turn };
  };

  // ---------------------------------------------------------------- tree poses
  var jointIndex = {};
  S.joints.forEach(function (j, i) { jointIndex[j.name] = i; });

  // Every link's frame in the root for chain joint values q (joints off the chain at 0), then moved so
  // that the chain's base is at the origin.
  function linkFrames(q) {
    var F = {};
    F[S.root] = IDENTITY.slice();
    S.tree.forEach(function (s) {
      var i = jointIndex[s.joint.name];
      F[s.name] = mul(F[s.parent], segmentPose(s, i === undefined ? 0 : q[i]));
    });
    var toBase = inverse(F[S.base] || IDENTITY);
    Object.keys(F).forEach(function (k) { F[k] = mul(toBase, F[k]); });
    return F;
  }

  // ---------------------------------------------------------------- three.js scene
  THREE.Object3D.DefaultUp.set(0, 0, 1);
  var host = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  host.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf2f2ee);
  var camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  var HOME = { eye: new THREE.Vector3(2.6, -2.4, 1.9), target: new THREE.Vector3(0.5, 0, 0.6) };
  // With a weld job: the home view looks at the middle between the arm and the programmed points.
  if (S.path && S.path.points.length) {
    var c = new THREE.Vector3();
    S.path.points.forEach(function (p) { c.add(new THREE.Vector3(p.target[3], p.target[7], p.target[11])); });
    c.multiplyScalar(1 / S.path.points.length);
    HOME.target.copy(c).add(new THREE.Vector3(0, 0, 0.6)).multiplyScalar(0.5);
    HOME.eye.copy(HOME.target).add(new THREE.Vector3(2.1, -2.4, 1.6));
  }
  function resetView() {
    camera.position.copy(HOME.eye);
    controls.target.copy(HOME.target);
    controls.update();
  }
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666655, 0.9));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(3, -2, 5);
  scene.add(sun);
  var grid = new THREE.GridHelper(6, 30, 0x888888, 0xcccccc);  // 0.2 m squares, 1 m lines darker
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  var origin = new THREE.AxesHelper(0.3);
  scene.add(origin);

  var Box = THREE.BoxBufferGeometry || THREE.BoxGeometry;
  var Cyl = THREE.CylinderBufferGeometry || THREE.CylinderGeometry;
  var Sph = THREE.SphereBufferGeometry || THREE.SphereGeometry;

  function setMatrix(obj, f) {
    obj.matrixAutoUpdate = false;
    obj.matrix.set(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9], f[10], f[11], 0, 0, 0, 1);
    obj.matrixWorldNeedsUpdate = true;
  }

  // ---------------------------------------------------------------- meshes (binary or ASCII STL)
  function decodeBase64(text) {
    var bin = atob(text), out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  function stlGeometry(bytes) {
    var pos = [];
    var dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    var n = bytes.length >= 84 ? dv.getUint32(80, true) : -1;
    if (n >= 0 && 84 + 50 * n === bytes.length) {
      for (var t = 0; t < n; t++)
        for (var v = 0; v < 3; v++)
          for (var c = 0; c < 3; c++) pos.push(dv.getFloat32(84 + 50 * t + 12 + 12 * v + 4 * c, true));
    } else {
      var text = new TextDecoder().decode(bytes), re = /vertex\s+(\S+)\s+(\S+)\s+(\S+)/g, m;
      while ((m = re.exec(text)) !== null) pos.push(+m[1], +m[2], +m[3]);
    }
    pos.length -= pos.length % 9;  // whole triangles only
    for (var k = 0; k < pos.length; k++) if (!isFinite(pos[k])) return null;
    if (pos.length === 0) return null;
    var g = new THREE.BufferGeometry();
    g.setAttribute ? g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3))
                   : g.addAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    g.computeVertexNormals();
    return g;
  }

  // A DAE file through three.js' ColladaLoader (Debian's, inlined when the model has DAE meshes), its
  // unit kept and its up-axis turn undone: a URDF mesh is in its link's coordinates, z up. A file the
  // loader cannot read gives null and its reason (the loader's console.error or exception, caught here,
  // so that it is noted in the panel rather than logged as a page error).
  function daeObject(text) {
    if (!THREE.ColladaLoader) return { reason: 'is not drawn: the page has no ColladaLoader' };
    var said = [], original = console.error, dae = null;
    console.error = function () { said.push(Array.prototype.slice.call(arguments).join(' ')); };
    try {
      dae = new THREE.ColladaLoader().parse(text, '');
    } catch (e) {
      said.push(String(e && e.message || e));
    } finally {
      console.error = original;
    }
    if (!dae || !dae.scene || said.length)
      return { reason: 'is not a COLLADA file three.js can read (' + (said.join('; ').split('\n')[0] || 'no scene') + ')' };
    dae.scene.quaternion.set(0, 0, 0, 1);
    return { object: dae.scene };
  }

  var notes = [], meshBytes = {};
  function meshFile(name) {
    var k = (window.KUKA_MESHES || {})[name];
    if (typeof k !== 'number' || !window.KUKA_MESH_DATA || k >= window.KUKA_MESH_DATA.length) return null;
    if (!meshBytes[k]) meshBytes[k] = decodeBase64(window.KUKA_MESH_DATA[k]);
    return meshBytes[k];
  }
  function meshGeometry(shape) {
    var bytes = meshFile(shape.mesh);
    var info = S.meshes[shape.mesh] || {}, reason = info.note || 'is not drawn';
    if (bytes && info.format === 'stl') {
      var g = stlGeometry(bytes);
      if (g) return { geometry: g, scale: shape.scale };
      reason = 'is not an STL file the viewer can read (no whole, finite triangles)';
    }
    if (bytes && info.format === 'dae') {
      var o = daeObject(new TextDecoder().decode(bytes));
      if (o.object) return { object: o.object, scale: shape.scale };
      reason = o.reason;
    }
    notes.push('mesh \'' + shape.mesh + '\' ' + reason + ' (drawn as a 0.1 m box)');
    return { geometry: new Box(0.1, 0.1, 0.1), scale: [1, 1, 1], placeholder: true };
  }
  Object.keys(S.meshes).forEach(function (name) {
    if (S.meshes[name].outside) notes.push('mesh \'' + name + '\' is outside the model\'s folder: ' + S.meshes[name].outside);
  });

  function shapeGeometry(shape) {
    if (shape.kind === 'box') return { geometry: new Box(shape.size[0], shape.size[1], shape.size[2]) };
    if (shape.kind === 'sphere') return { geometry: new Sph(shape.radius, 24, 16) };
    if (shape.kind === 'cylinder') {
      var g = new Cyl(shape.radius, shape.radius, shape.length, 32);
      g.rotateX(Math.PI / 2);  // three's cylinders are along y, URDF's along z
      return { geometry: g };
    }
    return meshGeometry(shape);
  }

  // The drawn object of a shape (a mesh, or a DAE's group with the given material on every mesh of it)
  // in a holder at the shape's origin.
  function shapeObject(shape, material) {
    var made = shapeGeometry(shape), mesh;
    if (made.object) {
      mesh = made.object;
      mesh.traverse(function (o) { if (o.isMesh) o.material = material; });
    } else {
      mesh = new THREE.Mesh(made.geometry, made.placeholder ? new THREE.MeshBasicMaterial({ color: 0xaa00aa, wireframe: true }) : material);
    }
    var holder = new THREE.Group();
    setMatrix(holder, shape.origin);
    if (made.scale) mesh.scale.multiply(new THREE.Vector3(made.scale[0], made.scale[1], made.scale[2]));
    holder.add(mesh);
    return { holder: holder, mesh: mesh };
  }

  // ---------------------------------------------------------------- links, frames, joint axes
  var linkGroups = {}, linkMeshes = {}, frameHelpers = [], axisHelpers = [], comObjects = [], collisionObjects = [];
  var groupMaterials = {};  // collision group (link, tool shape, cell object) -> the materials to colour red
  var showFindings = S.findings !== null;
  var COLLISION_BLUE = 0x3355aa, COLLISION_RED = 0xff0000;
  S.links.forEach(function (link) {
    var group = new THREE.Group();
    group.name = link.name;
    scene.add(group);
    linkGroups[link.name] = group;
    linkMeshes[link.name] = [];
    groupMaterials[link.name] = [];
    link.visuals.forEach(function (v) {
      var c = v.rgba || [0.75, 0.75, 0.75, 1];
      var mat = new THREE.MeshLambertMaterial({ color: new THREE.Color(c[0], c[1], c[2]), transparent: showFindings || c[3] < 1,
                                                 opacity: showFindings ? 0.45 : c[3] });
      var o = shapeObject(v, mat);
      groupMaterials[link.name].push({ material: mat, colour: mat.color.getHex() });  // red in a collision
      o.mesh.userData.link = link.name;
      group.add(o.holder);
      linkMeshes[link.name].push(o.mesh);
    });
    var axes = new THREE.AxesHelper(0.12);
    axes.visible = false;
    group.add(axes);
    frameHelpers.push(axes);
    link.collisions.forEach(function (c) {  // shown with the "collision shapes" toggle
      if (c.kind === 'mesh' && !S.meshes[c.mesh]) return;  // a mesh no visual names: not in the page
      var mat = new THREE.MeshBasicMaterial({ color: COLLISION_BLUE, wireframe: true });
      var o = shapeObject(c, mat);
      group.add(o.holder);
      collisionObjects.push(o.holder);
      groupMaterials[link.name].push({ material: mat, colour: COLLISION_BLUE });
    });
    if (showFindings) {
      if (link.inertial && link.inertial.mass > 0) {
        var r = 0.025 * Math.cbrt(link.inertial.mass);  // volume in proportion to the mass
        var com = new THREE.Mesh(new Sph(r, 16, 12), new THREE.MeshLambertMaterial({ color: 0x1a7f37 }));
        com.position.set(link.inertial.com[0], link.inertial.com[1], link.inertial.com[2]);
        com.userData.link = link.name;
        group.add(com);
        comObjects.push(com);
      }
    }
  });
  // The joint axes: an arrow at the joint origin along its axis, in the parent link's frame.
  S.tree.forEach(function (s) {
    if (s.joint.type === 'none') return;
    var a = s.joint.axis, o = s.joint.origin;
    var arrow = new THREE.ArrowHelper(new THREE.Vector3(a[0], a[1], a[2]), new THREE.Vector3(o[0], o[1], o[2]), 0.25,
                                      s.joint.type === 'rot' ? 0x0077cc : 0xcc7700, 0.06, 0.03);
    (linkGroups[s.parent] || scene).add(arrow);
    axisHelpers.push(arrow);
  });

  // ---------------------------------------------------------------- panel: sliders and the tip
  var q = S.joints.map(function (j) { return j.q0; });
  var sliders = [];
  function jointRange(j) {
    var span = j.type === 'prismatic' ? 1 : 2 * Math.PI;
    return { lo: j.lower === null ? -span : j.lower, hi: j.upper === null ? span : j.upper };
  }
  function nearLimit(i, value) {
    var j = S.joints[i];
    if (j.lower === null || j.upper === null) return false;
    var margin = 0.1 * (j.upper - j.lower);
    return value - j.lower < margin || j.upper - value < margin;
  }
  var jointsBox = document.getElementById('joints');
  S.joints.forEach(function (j, i) {
    var row = document.createElement('div');
    row.className = 'joint';
    var r = jointRange(j), rot = j.type !== 'prismatic';
    row.innerHTML = '<label></label><input type="range"><span class="value"></span>';
    row.querySelector('label').textContent = j.name;
    var input = row.querySelector('input');
    input.min = r.lo; input.max = r.hi; input.step = 'any'; input.value = j.q0;
    input.addEventListener('input', function () { q[i] = +input.value; sampleShown = null; update(); });
    jointsBox.appendChild(row);
    sliders.push({ row: row, input: input, value: row.querySelector('.value'), rot: rot });
  });

  function fmt(v, d) { return (Math.abs(v) < 0.5 * Math.pow(10, -d) ? 0 : v).toFixed(d); }

  function update() {
    var F = linkFrames(q);
    Object.keys(linkGroups).forEach(function (name) { if (F[name]) setMatrix(linkGroups[name], F[name]); });
    sliders.forEach(function (s, i) {
      s.value.textContent = s.rot ? fmt(q[i] * DEG, 2) + '°' : fmt(q[i] * 1000, 1) + ' mm';
      s.row.classList.toggle('near', nearLimit(i, q[i]));
      if (+s.input.value !== q[i]) s.input.value = q[i];
    });
    var r = kv.fk(q);
    var pose = function (p) {
      return 'X ' + fmt(p.x, 1) + '  Y ' + fmt(p.y, 1) + '  Z ' + fmt(p.z, 1) + ' mm\nA ' + fmt(p.a, 2) + '  B ' +
             fmt(p.b, 2) + '  C ' + fmt(p.c, 2) + ' °';
    };
    document.getElementById('tip').textContent = pose(r.xyzabc) +
        '\nS ' + (r.status === null ? 'n/a' : '\'B' + ('00' + r.status.toString(2)).slice(-3) + '\'') +
        '  T ' + (r.turn === null ? 'n/a' : '\'B' + ('00000' + r.turn.toString(2)).slice(-6) + '\'') +
        (S.path && S.path.tool ? '\nTCP (torch) in ' + S.base + ':\n' + pose(xyzabc(mul(r.frame, S.path.tool))) : '');
    kv.q = q.slice();
    kv.nearLimitSliders = sliders.filter(function (s) { return s.row.classList.contains('near'); }).length;
    if (torch && F[S.tip]) setMatrix(torch, F[S.tip]);
    showCollisions();
  }
  kv.setJoints = function (values) { q = values.slice(); sampleShown = null; update(); render(); return kv.fk(q); };

  // ---------------------------------------------------------------- the path (weld job, trajectory)
  var P = S.path, torch = null, cursor = null, pathLine = null, pathColours = {};
  function speeds() {
    var v = [];
    for (var i = 0; i < P.t.length; i++) {
      var a = P.xyz[Math.max(0, i - 1)], b = P.xyz[Math.min(P.t.length - 1, i + 1)];
      var dt = P.t[Math.min(P.t.length - 1, i + 1)] - P.t[Math.max(0, i - 1)];
      v.push(dt > 0 ? Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) / dt : 0);
    }
    return v;
  }
  function label(text, colour) {
    var canvas = document.createElement('canvas');
    canvas.width = 256; canvas.height = 64;
    var ctx = canvas.getContext('2d');
    ctx.font = 'bold 30px sans-serif';
    ctx.fillStyle = colour;
    ctx.fillText(text, 4, 42);
    var sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
    sprite.scale.set(0.24, 0.06, 1);
    return sprite;
  }
  function nearLimitSample(qs) {
    for (var i = 0; i < qs.length && i < S.joints.length; i++) if (nearLimit(i, qs[i])) return true;
    return false;
  }
  // A checked weld path by clearance: red in collision, yellow (0 mm) to green (100 mm and more), grey
  // where no pair was checked.
  function byClearance(n) {
    var c = new Float32Array(3 * n), C = P.collisions;
    for (var i = 0; i < n; i++) {
      var d = C.clearance[i], f = d === null ? 0 : Math.min(1, Math.max(0, d / 0.1));
      c.set(C.pair[i] >= 0 ? [0.9, 0, 0] : d === null ? [0.5, 0.5, 0.5] : [1 - 0.8 * f, 0.8, 0.1], 3 * i);
    }
    return c;
  }
  function drawPath() {
    var n = P.t.length, pos = new Float32Array(3 * n);
    // A loop, not Math.max.apply or a spread: those pass every sample as an argument, which overflows the
    // stack for long paths (~120k samples).
    var v = speeds(), vmax = 1e-9;
    for (var j = 0; j < v.length; j++) if (v[j] > vmax) vmax = v[j];
    var byMotion = new Float32Array(3 * n), bySpeed = new Float32Array(3 * n), near = [];
    for (var i = 0; i < n; i++) {
      pos.set(P.xyz[i], 3 * i);
      var mt = P.motion[i].toUpperCase();
      var m = mt === 'PTP' ? [0.15, 0.35, 0.9] : mt === 'LIN' ? [0.1, 0.65, 0.2] : [0.4, 0.4, 0.4];
      byMotion.set(m, 3 * i);
      var s = v[i] / vmax;
      bySpeed.set([s, 0.2, 1 - s], 3 * i);
      if (P.q[i].length === S.joints.length && nearLimitSample(P.q[i])) near.push(i);
    }
    pathColours = { motion: byMotion, speed: bySpeed };
    if (P.collisions) pathColours.clearance = byClearance(n);
    var g = new THREE.BufferGeometry();
    var attr = function (name, a) { g.setAttribute ? g.setAttribute(name, new THREE.BufferAttribute(a, 3)) : g.addAttribute(name, new THREE.BufferAttribute(a, 3)); };
    attr('position', pos);
    attr('color', byMotion.slice());
    pathLine = new THREE.Line(g, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors || true }));
    scene.add(pathLine);
    kv.pathPoints = n;
    kv.maxSpeed = vmax;
    // A marker where an axis is within 10 % of its range from a limit: the first sample of each run.
    kv.nearLimitSamples = near.length;
    var markers = 0;
    near.forEach(function (i, k) {
      if (k > 0 && near[k - 1] === i - 1) return;
      var mk = new THREE.Mesh(new Sph(0.02, 12, 8), new THREE.MeshBasicMaterial({ color: 0xff8800 }));
      mk.position.set(P.xyz[i][0], P.xyz[i][1], P.xyz[i][2]);
      scene.add(mk);
      markers++;
    });
    kv.nearLimitMarkers = markers;
  }
  function drawPoints() {
    kv.points = P.points.length;
    var prev = null;
    P.points.forEach(function (p) {
      var t = p.target, flag = p.errata !== '';
      var dot = new THREE.Mesh(new Sph(0.012, 12, 8), new THREE.MeshBasicMaterial({ color: flag ? 0xcc0000 : 0x222222 }));
      dot.position.set(t[3], t[7], t[11]);
      scene.add(dot);
      var frame = new THREE.AxesHelper(0.06);  // the point's TCP frame as programmed
      setMatrix(frame, t);
      scene.add(frame);
      var l = label('P' + p.index + (flag ? ' errata' : ''), flag ? '#c00' : '#222');
      l.position.set(t[3], t[7], t[11] + 0.05);
      scene.add(l);
      if (prev && p.motion.toUpperCase() === 'LIN') {  // a seam: the LIN motion from the previous point
        var g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(prev[3], prev[7], prev[11]), new THREE.Vector3(t[3], t[7], t[11])]);
        scene.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0xff5500 })));
      }
      prev = t;
    });
    if (P.workpiece) {
      var wp = new THREE.AxesHelper(0.2);
      setMatrix(wp, P.workpiece);
      scene.add(wp);
    }
  }
  function drawTorch() {
    if (!P.tool) return;
    var tcp = P.tool, len = Math.hypot(tcp[3], tcp[7], tcp[11]);
    torch = torch || new THREE.Group();
    var g = new Cyl(0.008, 0.025, len, 16);
    g.rotateX(Math.PI / 2);
    var body = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: 0x555555 }));
    var dir = new THREE.Vector3(tcp[3], tcp[7], tcp[11]).normalize();
    body.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), dir);
    body.position.set(tcp[3] / 2, tcp[7] / 2, tcp[11] / 2);
    torch.add(body);
    var tcpFrame = new THREE.AxesHelper(0.06);
    setMatrix(tcpFrame, tcp);
    torch.add(tcpFrame);
    scene.add(torch);
  }
  var anim = { playing: false, i: 0, last: null };
  function showSample(i) {
    anim.i = i;
    var scrub = document.getElementById('scrub');
    scrub.value = i;
    document.getElementById('time').textContent = 't = ' + P.t[i].toFixed(2) + ' s of ' + P.t[P.t.length - 1].toFixed(2) + ' s' +
        (P.motion[i] ? '  ' + P.motion[i].toUpperCase() : '');
    if (P.q[i].length === S.joints.length) { q = P.q[i].slice(); sampleShown = i; update(); }
    cursor.position.set(P.xyz[i][0], P.xyz[i][1], P.xyz[i][2]);
    kv.sample = i;
  }
  function step(now) {
    if (anim.playing) {
      var dt = anim.last === null ? 0 : (now - anim.last) / 1000;
      var t = P.t[anim.i] + dt, i = anim.i;
      while (i < P.t.length - 1 && P.t[i + 1] <= t) i++;
      if (i >= P.t.length - 1) { anim.playing = false; document.getElementById('play').textContent = 'Play'; }
      showSample(i);
    }
    anim.last = now;
  }
  function setupPath() {
    document.getElementById('pathbox').style.display = 'block';
    document.getElementById('pathlabel').textContent = (P.kind === 'weld' ? 'Weld job: ' : 'Trajectory: ') + P.label;
    drawPath();
    drawPoints();
    drawCellShapes();
    drawTorch();
    setupPathCollisions();
    cursor = new THREE.Mesh(new Sph(0.018, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffcc00 }));
    scene.add(cursor);
    var scrub = document.getElementById('scrub');
    scrub.max = P.t.length - 1;
    scrub.addEventListener('input', function () { anim.playing = false; showSample(+scrub.value); });
    document.getElementById('play').addEventListener('click', function () {
      anim.playing = !anim.playing;
      if (anim.playing && anim.i >= P.t.length - 1) anim.i = 0;
      this.textContent = anim.playing ? 'Pause' : 'Play';
    });
    if (P.collisions) {
      var option = document.createElement('option');
      option.value = 'clearance';
      option.textContent = 'clearance (red: in collision)';
      document.getElementById('colour').appendChild(option);
    }
    document.getElementById('colour').addEventListener('change', function () {
      pathLine.geometry.attributes.color.array.set(pathColours[this.value]);
      pathLine.geometry.attributes.color.needsUpdate = true;
    });
    kv.showSample = function (i) { showSample(i); render(); return kv.q; };
    showSample(0);
  }

  // ---------------------------------------------------------------- collisions (computed in C++, FCL)
  // The page has no collision code: it shows what kuka-kdl computed, at the --joints state
  // (S.state_collisions) and at each sample of a weld path (P.collisions), and draws the program's cell
  // objects (in the base) and torch shapes (on the flange, in the torch group).
  var cellObjects = [], redGroups = [], sampleShown = null, SC = S.state_collisions;
  var Plane = THREE.PlaneBufferGeometry || THREE.PlaneGeometry;
  function cellShapeObject(s, mat) {
    if (s.shape === 'half_space') {  // the solid below its frame's xy plane: its top as a 6 m quad
      var holder = new THREE.Group();
      setMatrix(holder, s.pose);
      holder.add(new THREE.Mesh(new Plane(6, 6), mat));
      return holder;
    }
    if (s.shape === 'mesh') {
      notes.push('cell shape \'' + s.name + '\': mesh \'' + s.mesh + '\' is not drawn (drawn as a 0.1 m box)');
      return shapeObject({ kind: 'box', size: [0.1, 0.1, 0.1], origin: s.pose }, mat).holder;
    }
    return shapeObject({ kind: s.shape, size: s.size, radius: s.size[0], length: s.size[1], origin: s.pose }, mat).holder;
  }
  function addCellShape(s, parent, floor) {
    var colour = floor ? 0x99998a : 0x8c7a66;
    var mat = new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity: floor ? 0.25 : 0.6,
                                              side: THREE.DoubleSide, depthWrite: !floor });
    var o = cellShapeObject(s, mat);
    parent.add(o);
    cellObjects.push(o);
    groupMaterials[s.name] = [{ material: mat, colour: colour }];
  }
  function drawCellShapes() {
    (P.objects || []).forEach(function (s) { addCellShape(s, scene, s.shape === 'half_space'); });
    if ((P.tool_shapes || []).length) {
      torch = torch || new THREE.Group();
      P.tool_shapes.forEach(function (s) { addCellShape(s, torch, false); });
      scene.add(torch);
    }
    kv.cellObjects = (P.objects || []).length;
    kv.toolShapes = (P.tool_shapes || []).length;
  }
  function restingTint(name) {
    return name === selected ? 0xffaa00 : findingLinks && findingLinks[name] ? 0x880000 : 0x000000;
  }
  function paint(name, red) {
    (groupMaterials[name] || []).forEach(function (m) { m.material.color.setHex(red ? COLLISION_RED : m.colour); });
    if (linkMeshes[name]) tint(name, red ? 0x660000 : restingTint(name));
  }
  // The groups shown red: those of the state's pairs in collision.
  function setRed(groups) {
    redGroups.forEach(function (g) { paint(g, false); });
    redGroups = groups.filter(function (g, i) { return groups.indexOf(g) === i && groupMaterials[g]; }).sort();
    redGroups.forEach(function (g) { paint(g, true); });
    kv.collidingGroups = redGroups.slice();
  }
  function mm(d) { return (1000 * d).toFixed(1) + ' mm'; }
  function pairText(p) { return p[0] + ' \u2013 ' + p[1]; }
  function sameQ(a, b) {
    if (a.length !== b.length) return false;
    for (var i = 0; i < a.length; i++) if (Math.abs(a[i] - b[i]) > 1e-9) return false;
    return true;
  }
  function sampleCollisions(i) {
    var C = P.collisions, k = C.pair[i], d = C.clearance[i], at = 'at t = ' + P.t[i].toFixed(2) + ' s: ';
    if (k >= 0) return { groups: C.pairs[k].slice(), text: at + 'in collision: ' + pairText(C.pairs[k]) };
    return { groups: [], text: at + (d === null ? 'no pair checked' : 'clearance ' + mm(d)) };
  }
  function jointsCollisions() {
    var groups = [];
    SC.pairs.forEach(function (p) { groups.push(p[0], p[1]); });
    var text = SC.pairs.length ? 'at --joints: in collision: ' + SC.pairs.map(pairText).join('; ')
             : SC.least ? 'at --joints: no collision; least distance ' + mm(SC.least.distance) + ': ' +
                          pairText([SC.least.a, SC.least.b])
             : 'at --joints: no pair checked (no collision geometry)';
    return { groups: groups, text: text };
  }
  // What is known of the sliders' state: a checked path sample's pair, the --joints state's pairs, or nothing.
  function showCollisions() {
    var r, state;
    if (sampleShown !== null && P && P.collisions) {
      r = sampleCollisions(sampleShown); state = 'sample';
    } else if (SC && sameQ(q, SC.q)) {
      r = jointsCollisions(); state = 'joints';
    } else if (SC || (P && P.collisions)) {
      r = { groups: [], text: 'collisions: not known here: they are known only at the --joints state and along ' +
                              'the path (computed by kuka-kdl with FCL; the page computes none)' };
      state = 'unknown';
    } else {
      r = { groups: [], text: 'collisions: not checked (kuka-kdl view --joints checks that state, kuka-kdl weld its path)' };
      state = 'none';
    }
    setRed(r.groups);
    document.getElementById('collisionstate').textContent = r.text;
    kv.collisionState = state;
    kv.collisionText = r.text;
  }
  // The path's line: its first collision (with the depth) or its least clearance, and a button to go there.
  function setupPathCollisions() {
    var C = P.collisions, line = document.getElementById('pathclearance'), jump = document.getElementById('clearancejump');
    var c = C ? C.first || C.least : null, text;
    if (!C) text = P.kind === 'weld' ? 'collisions: not checked along this path' : '';
    else if (C.first) text = 'first collision at t = ' + c.t.toFixed(2) + ' s: ' + pairText([c.a, c.b]) + ', depth ' + mm(-c.distance);
    else if (C.least) text = 'least clearance ' + mm(c.distance) + ': ' + pairText([c.a, c.b]) + ' at t = ' + c.t.toFixed(2) + ' s';
    else text = 'collisions: no pair checked';
    line.textContent = text;
    jump.style.display = c ? 'inline' : 'none';
    jump.addEventListener('click', function () {
      anim.playing = false;
      document.getElementById('play').textContent = 'Play';
      showSample(c.sample);
      render();
    });
    kv.pathClearance = text;
    kv.clearanceSample = c ? c.sample : null;
  }

  // ---------------------------------------------------------------- validator findings
  var selected = null;
  function elementLink(element) {
    var m = /^(link|joint) '([^']*)'/.exec(element || '');
    if (!m) return null;
    if (m[1] === 'link') return m[2];
    var s = S.tree.filter(function (t) { return t.joint.name === m[2]; })[0];
    return s ? s.name : null;
  }
  function tint(name, colour) {
    (linkMeshes[name] || []).forEach(function (object) {
      object.traverse(function (o) { if (o.isMesh && o.material.emissive) o.material.emissive.setHex(colour); });
    });
  }
  kv.select = function (element) {
    var name = elementLink(element) || (linkGroups[element] ? element : null);
    if (selected) tint(selected, findingLinks[selected] ? 0x880000 : 0x000000);
    selected = name;
    if (name) tint(name, 0xffaa00);
    document.querySelectorAll('#findings li').forEach(function (li) { li.classList.toggle('sel', li.dataset.link === name && name !== null); });
    document.getElementById('selected').textContent = name ? 'selected: ' + name : '';
    render();
    return name;
  };
  var findingLinks = {};
  function setupFindings() {
    document.getElementById('findingsbox').style.display = 'block';
    var list = document.getElementById('findings');
    S.findings.forEach(function (f) {
      var li = document.createElement('li');
      li.className = f.severity;
      li.textContent = f.severity + ' [' + f.code + '] ' + (f.element ? f.element + ': ' : '') + f.message + (f.line ? ' (line ' + f.line + ')' : '');
      var link = elementLink(f.element);
      li.dataset.link = link || '';
      li.addEventListener('click', function () { kv.select(f.element); });
      list.appendChild(li);
      if (link && f.severity !== 'info') findingLinks[link] = true;
    });
    Object.keys(findingLinks).forEach(function (name) { tint(name, 0x880000); });
    document.getElementById('verdict').textContent = S.valid ? 'valid' : 'INVALID';
    kv.findings = S.findings.length;
    kv.findingLinks = Object.keys(findingLinks).sort();
    kv.comSpheres = comObjects.length;
  }

  // ---------------------------------------------------------------- controls, resizing, rendering
  function render() { renderer.render(scene, camera); }
  function resize() {
    var w = host.clientWidth || 800, h = host.clientHeight || 600;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }
  function toggle(id, objects) {
    var box = document.getElementById(id);
    var apply = function () { objects.forEach(function (o) { o.visible = box.checked; }); render(); };
    box.addEventListener('change', apply);
    apply();
  }
  document.getElementById('title').textContent = S.robot + ': ' + S.base + ' \u2192 ' + S.tip;
  document.getElementById('reset').addEventListener('click', function () { resetView(); render(); });
  window.addEventListener('resize', resize);
  if (P) setupPath();
  if (S.findings) setupFindings();
  toggle('frames', frameHelpers);
  toggle('axes', axisHelpers);
  document.getElementById('collision').checked = showFindings;  // the validator's view shows them at first
  toggle('collision', collisionObjects);
  toggle('cell', cellObjects);
  document.getElementById('cellbox').style.display = cellObjects.length ? 'inline' : 'none';
  kv.visibleCollisionShapes = function () { return collisionObjects.filter(function (o) { return o.visible; }).length; };
  kv.visibleCellShapes = function () { return cellObjects.filter(function (o) { return o.visible; }).length; };
  document.getElementById('notes').textContent = notes.join('\n');
  resetView();
  update();
  resize();
  function loop(now) { step(now); controls.update(); render(); requestAnimationFrame(loop); }
  requestAnimationFrame(loop);
  var meshCount = 0;
  Object.keys(linkMeshes).forEach(function (k) { meshCount += linkMeshes[k].length; });
  kv.links = Object.keys(linkGroups).length;
  kv.linkMeshes = meshCount;
  kv.frames = frameHelpers.length;
  kv.jointAxes = axisHelpers.length;
  kv.collisionShapes = collisionObjects.length;
  kv.notes = notes;
  kv.scene = scene;
  kv.resetView = function () { resetView(); render(); };
  kv.ready = true;
})();
