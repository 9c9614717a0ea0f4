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
  // The home view: from the front right and above, aimed and at the distance that fit the points of what
  // must be seen (fitPoints: the corners of each link mesh's box, the path, the points, the torch, the cell
  // objects, as drawn now) into the canvas with a margin.
  var VIEW_DIR = new THREE.Vector3(0.62, -0.62, 0.48).normalize(), FIT_MARGIN = 0.9;
  function resetView() {
    var pts = fitPoints();
    var right = new THREE.Vector3().crossVectors(VIEW_DIR.clone().negate(), camera.up).normalize();
    var up = new THREE.Vector3().crossVectors(right, VIEW_DIR.clone().negate()).normalize();
    var tanV = Math.tan(camera.fov * Math.PI / 360) * FIT_MARGIN, tanH = tanV * camera.aspect;
    // The least distance from target that has each point inside the frustum: |x| <= tanH·(dist − z),
    // |y| <= tanV·(dist − z) in the camera's axes.
    var fitDistance = function (target) {
      var dist = 0.3;
      pts.forEach(function (p) {
        var c = p.clone().sub(target), z = c.dot(VIEW_DIR);
        dist = Math.max(dist, z + Math.abs(c.dot(right)) / tanH, z + Math.abs(c.dot(up)) / tanV);
      });
      return dist;
    };
    var target = new THREE.Box3().setFromPoints(pts).getCenter(new THREE.Vector3());
    for (var pass = 0; pass < 4; pass++) {  // aim at the middle of what is seen: equal margins on opposite sides
      var dist = fitDistance(target), lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
      pts.forEach(function (p) {
        var c = p.clone().sub(target), d = dist - c.dot(VIEW_DIR), x = c.dot(right) / (d * tanH), y = c.dot(up) / (d * tanV);
        lo = [Math.min(lo[0], x), Math.min(lo[1], y)];
        hi = [Math.max(hi[0], x), Math.max(hi[1], y)];
      });
      target.addScaledVector(right, 0.5 * (lo[0] + hi[0]) * dist * tanH).addScaledVector(up, 0.5 * (lo[1] + hi[1]) * dist * tanV);
    }
    dist = fitDistance(target);
    camera.position.copy(target).addScaledVector(VIEW_DIR, dist);
    camera.near = Math.max(0.005, dist / 500);
    camera.far = Math.max(100, 10 * dist);
    camera.updateProjectionMatrix();
    controls.target.copy(target);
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
  function note(text) { if (notes.indexOf(text) < 0) notes.push(text); }
  function meshFile(name) {
    var k = (window.KUKA_MESHES || {})[name];
    if (typeof k !== 'number' || !window.KUKA_MESH_DATA || k >= window.KUKA_MESH_DATA.length) return null;
    if (!meshBytes[k]) meshBytes[k] = decodeBase64(window.KUKA_MESH_DATA[k]);
    return meshBytes[k];
  }
  // A mesh's geometry or object, or { reason } when it cannot be drawn (the caller draws the link's stick).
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
    return { reason: reason };
  }
  Object.keys(S.meshes).forEach(function (name) {
    if (S.meshes[name].outside) note('mesh \'' + name + '\' is outside the model\'s folder: ' + S.meshes[name].outside);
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

  // ---------------------------------------------------------------- sticks (links without geometry)
  // A link drawn as a stick: a cylinder from its origin to each child joint's origin (where the child's
  // axis is, in this link's frame), a sphere at its own joint, a disc under the root; sized from the
  // arm's reach (the farthest link origin from the base with every joint at 0).
  var REACH = (function () {
    var F = linkFrames(S.joints.map(function () { return 0; })), r = 0;
    Object.keys(F).forEach(function (k) { r = Math.max(r, Math.hypot(F[k][3], F[k][7], F[k][11])); });
    return Math.max(r, 0.2);
  })();
  var STICK = Math.min(0.05, Math.max(0.004, 0.014 * REACH));  // the cylinders' radius (m)
  var movableChild = {}, children = {};
  S.tree.forEach(function (s) {
    if (s.joint.type !== 'none') movableChild[s.name] = true;
    (children[s.parent] = children[s.parent] || []).push(s.joint.origin);
  });
  // The stick of a link (a group), or null when it has nothing to draw (a frame at its parent's joint, with
  // no child away from it) unless \p always (a mesh that cannot be drawn: at least the joint's sphere).
  function stickObject(name, material, jointMaterial, always) {
    var group = new THREE.Group(), seen = [];
    (children[name] || []).forEach(function (o) {
      var len = Math.hypot(o[0], o[1], o[2]);
      if (len < 1e-6 || seen.some(function (e) { return Math.hypot(e[0] - o[0], e[1] - o[1], e[2] - o[2]) < 1e-6; })) return;
      seen.push(o);
      var c = new THREE.Mesh(new Cyl(STICK, STICK, len, 16), material);
      c.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(o[0] / len, o[1] / len, o[2] / len));
      c.position.set(o[0] / 2, o[1] / 2, o[2] / 2);
      group.add(c);
    });
    if (movableChild[name] || always) group.add(new THREE.Mesh(new Sph(1.7 * STICK, 20, 14), jointMaterial));
    if (name === S.root) {
      var disc = new Cyl(4 * STICK, 4 * STICK, STICK, 32);
      disc.rotateX(Math.PI / 2);
      var base = new THREE.Mesh(disc, jointMaterial);
      base.position.z = STICK / 2;
      group.add(base);
    }
    return group.children.length ? group : null;
  }

  // The drawn object of a shape (a mesh, or a DAE's group with the given material on every mesh of it)
  // in a holder at the shape's origin; a mesh that cannot be drawn is the link's stick (noted).
  function shapeObject(shape, material, link) {
    var made = shapeGeometry(shape), mesh, holder = new THREE.Group();
    if (made.reason !== undefined) {
      note('mesh \'' + shape.mesh + '\' ' + made.reason + ' (drawn as ' + (link ? 'the stick of link \'' + link + '\'' : 'a 0.1 m box') + ')');
      mesh = link ? stickObject(link, material, material, true) : new THREE.Mesh(new Box(0.1, 0.1, 0.1), material);
      mesh.userData.placeholder = true;
      holder.add(mesh);
      return { holder: holder, mesh: mesh, placeholder: true };
    }
    if (made.object) {
      mesh = made.object;
      mesh.traverse(function (o) { if (o.isMesh) o.material = material; });
    } else {
      mesh = new THREE.Mesh(made.geometry, material);
    }
    setMatrix(holder, shape.origin);
    if (made.scale) mesh.scale.multiply(new THREE.Vector3(made.scale[0], made.scale[1], made.scale[2]));
    holder.add(mesh);
    return { holder: holder, mesh: mesh };
  }

  // ---------------------------------------------------------------- links, frames, joint axes
  var linkGroups = {}, linkMeshes = {}, frameHelpers = [], axisHelpers = [], comObjects = [], collisionObjects = [];
  var groupMaterials = {};  // collision group (link, tool shape, cell object) -> the materials to colour red
  var showFindings = S.findings !== null;
  var COLLISION_BLUE = 0x3355aa, COLLISION_RED = 0xff0000, PLACEHOLDER = 0xb03cb0;
  // A URDF without any <visual>: every link is drawn as its stick (noted in the panel).
  var kinematicsOnly = S.links.every(function (l) { return l.visuals.length === 0; });
  var stickLinks = [], placeholders = 0;
  function lambert(colour, opacity) {
    var transparent = showFindings || opacity < 1;
    return new THREE.MeshLambertMaterial({ color: colour, transparent: transparent, opacity: showFindings ? 0.45 : opacity });
  }
  function addLinkMesh(link, object, material) {
    object.userData.link = link;
    object.traverse(function (o) { o.userData.link = link; });
    linkMeshes[link].push(object);
    groupMaterials[link].push({ material: material, colour: material.color.getHex() });  // red in a collision
  }
  S.links.forEach(function (link) {
    var group = new THREE.Group();
    group.name = link.name;
    scene.add(group);
    linkGroups[link.name] = group;
    linkMeshes[link.name] = [];
    groupMaterials[link.name] = [];
    link.visuals.forEach(function (v) {
      var c = v.rgba || [0.75, 0.75, 0.75, 1];
      var mat = lambert(new THREE.Color(c[0], c[1], c[2]), c[3]);
      var o = shapeObject(v, mat, link.name);
      if (o.placeholder) { mat.color.setHex(PLACEHOLDER); placeholders++; }
      group.add(o.holder);
      addLinkMesh(link.name, o.mesh, mat);
    });
    if (kinematicsOnly) {
      var stickMat = lambert(new THREE.Color(0.62, 0.64, 0.67), 1), jointMat = lambert(new THREE.Color(0.93, 0.55, 0.12), 1);
      var stick = stickObject(link.name, stickMat, jointMat, false);
      if (stick) {
        group.add(stick);
        addLinkMesh(link.name, stick, stickMat);
        groupMaterials[link.name].push({ material: jointMat, colour: jointMat.color.getHex() });
        stickLinks.push(link.name);
      }
    }
    var axes = new THREE.AxesHelper(0.12);
    axes.visible = false;
    group.add(axes);
    frameHelpers.push(axes);
    link.collisions.forEach(function (c) {  // shown with the "collision shapes" toggle
      if (c.kind === 'mesh' && !S.meshes[c.mesh]) return;  // a mesh no visual names: not in the page
      var mat = new THREE.MeshBasicMaterial({ color: COLLISION_BLUE, wireframe: true });
      var o = shapeObject(c, mat, link.name);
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
  if (kinematicsOnly)
    note('kinematics only (the URDF has no <visual>): ' + stickLinks.length + ' of ' + S.links.length +
         ' links drawn as sticks, joint origin to joint origin, with spheres at the joints (' +
         (1000 * 2 * STICK).toFixed(0) + ' mm thick, from the reach ' + REACH.toFixed(2) + ' m)');
  // The joint axes: an arrow at the joint origin along its axis, in the parent link's frame; 0.25 m, or
  // 15 % of the reach for a smaller arm.
  var ARROW = Math.min(0.25, Math.max(0.05, 0.15 * REACH));
  S.tree.forEach(function (s) {
    if (s.joint.type === 'none') return;
    var a = s.joint.axis, o = s.joint.origin;
    var arrow = new THREE.ArrowHelper(new THREE.Vector3(a[0], a[1], a[2]), new THREE.Vector3(o[0], o[1], o[2]), ARROW,
                                      s.joint.type === 'rot' ? 0x0077cc : 0xcc7700, 0.24 * ARROW, 0.12 * ARROW);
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
  // ---------------------------------------------------------------- assumed values
  // What the model's own comments call ASSUMED or INFERRED (per joint: its quantity, e.g. the shipped
  // models' effort limits), and a weld job's torch when it is kuka-kdl weld's assumed default.
  function assumedOf(joint) { return S.assumed.filter(function (a) { return a.joint === joint; }); }
  function jointTitle(j) {
    var rot = j.type !== 'prismatic', k = rot ? DEG : 1000, unit = rot ? '\u00b0' : ' mm';
    var parts = [j.name];
    if (j.lower !== null && j.upper !== null) parts.push((j.lower * k).toFixed(1) + ' to ' + (j.upper * k).toFixed(1) + unit);
    if (j.velocity !== null && j.velocity > 0) parts.push((j.velocity * k).toFixed(1) + unit + '/s');
    if (j.effort !== null && j.effort > 0) parts.push(j.effort + (rot ? ' N\u00b7m' : ' N'));
    var a = assumedOf(j.name).map(function (x) { return x.text; });
    return parts.join(', ') + (a.length ? ' (' + a.join('; ') + ')' : '');
  }
  function assumedLines() {
    var lines = [], groups = {}, order = [];
    S.assumed.forEach(function (a) {
      var key = a.joint ? a.quantity + '\u0000' + a.text : '\u0001' + a.text;
      if (!groups[key]) { groups[key] = { a: a, joints: [] }; order.push(key); }
      if (a.joint) groups[key].joints.push(a.joint);
    });
    order.forEach(function (key) {
      var g = groups[key];
      lines.push(g.a.joint ? (g.a.quantity ? g.a.quantity + ' limit of ' : '') + g.joints.join(', ') + ': ' + g.a.text
                           : 'model: ' + g.a.text);
    });
    if (S.path && (S.path.tool_assumed || S.path.payload_assumed)) {
      var what = [];
      if (S.path.tool_assumed) what.push('TOOL ' + poseText(xyzabc(S.path.tool)).replace('\n', ' '));
      if (S.path.payload_assumed) what.push('payload ' + S.path.payload.toFixed(1) + ' kg');
      lines.push('torch ' + what.join(', ') + ': ASSUMED (kuka-kdl weld\'s default torch; its --tool and --payload give yours)');
    }
    return lines;
  }

  var jointsBox = document.getElementById('joints');
  S.joints.forEach(function (j, i) {
    var row = document.createElement('div');
    row.className = 'joint';
    var r = jointRange(j), rot = j.type !== 'prismatic';
    row.innerHTML = '<label></label><input type="range"><span class="value"></span>';
    var name = row.querySelector('label');
    name.textContent = j.name;
    name.title = jointTitle(j);  // the whole name, its limits and what of them is assumed
    var input = row.querySelector('input');
    input.min = r.lo; input.max = r.hi; input.step = 'any'; input.value = j.q0;
    input.addEventListener('input', function () { q[i] = +input.value; sampleShown = null; update(); });
    jointsBox.appendChild(row);
    sliders.push({ row: row, input: input, value: row.querySelector('.value'), rot: rot });
  });

  function fmt(v, d) { return (Math.abs(v) < 0.5 * Math.pow(10, -d) ? 0 : v).toFixed(d); }
  function poseText(p) {
    return 'X ' + fmt(p.x, 1) + '  Y ' + fmt(p.y, 1) + '  Z ' + fmt(p.z, 1) + ' mm\nA ' + fmt(p.a, 2) + '  B ' +
           fmt(p.b, 2) + '  C ' + fmt(p.c, 2) + ' \u00b0';
  }

  function update() {
    var F = linkFrames(q);
    Object.keys(linkGroups).forEach(function (name) { if (F[name]) setMatrix(linkGroups[name], F[name]); });
    sliders.forEach(function (s, i) {
      s.value.textContent = s.rot ? fmt(q[i] * DEG, 2) + '°' : fmt(q[i] * 1000, 1) + ' mm';
      s.row.classList.toggle('near', nearLimit(i, q[i]));
      if (+s.input.value !== q[i]) s.input.value = q[i];
    });
    var r = kv.fk(q);
    document.getElementById('tip').textContent = poseText(r.xyzabc) +
        '\nS ' + (r.status === null ? 'n/a' : '\'B' + ('00' + r.status.toString(2)).slice(-3) + '\'') +
        '  T ' + (r.turn === null ? 'n/a' : '\'B' + ('00000' + r.turn.toString(2)).slice(-6) + '\'') +
        (S.path && S.path.tool ? '\nTCP (' + (S.path.tool_assumed ? 'assumed torch' : 'torch') + ') in ' + S.base + ':\n' +
                                 poseText(xyzabc(mul(r.frame, S.path.tool))) : '');
    kv.q = q.slice();
    kv.nearLimitSliders = sliders.filter(function (s) { return s.row.classList.contains('near'); }).length;
    if (torch && F[S.tip]) setMatrix(torch, F[S.tip]);
    showCollisions();
    dirty = true;  // drawn on the next frame
  }
  kv.setJoints = function (values) { q = values.slice(); sampleShown = null; update(); render(); return kv.fk(q); };

  // ---------------------------------------------------------------- the path (weld job, trajectory)
  var P = S.path, torch = null, cursor = null, pathLine = null, pathColours = {}, motionsSeen = {};
  function speeds() {
    var v = [];
    for (var i = 0; i < P.t.length; i++) {
      var a = P.xyz[Math.max(0, i - 1)], b = P.xyz[Math.min(P.t.length - 1, i + 1)];
      var dt = P.t[Math.min(P.t.length - 1, i + 1)] - P.t[Math.max(0, i - 1)];
      v.push(dt > 0 ? Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) / dt : 0);
    }
    return v;
  }
  function nearLimitSample(qs) {
    for (var i = 0; i < qs.length && i < S.joints.length; i++) if (nearLimit(i, qs[i])) return true;
    return false;
  }
  // ---------------------------------------------------------------- colourings and their legend
  // Each colouring is one function of a sample, used for the path and for its legend's scale.
  var CLEAR_MM = 100;  // clearance colouring: yellow at 0 mm to green at CLEAR_MM and more
  function motionColour(mt) { return mt === 'PTP' ? [0.15, 0.35, 0.9] : mt === 'LIN' ? [0.1, 0.65, 0.2] : [0.4, 0.4, 0.4]; }
  function speedColour(f) { return [f, 0.2, 1 - f]; }  // f: the speed / the largest speed
  function clearanceColour(mm) { var f = Math.min(1, Math.max(0, mm / CLEAR_MM)); return [1 - 0.8 * f, 0.8, 0.1]; }
  var IN_COLLISION = [0.9, 0, 0], NOT_CHECKED = [0.5, 0.5, 0.5];
  function byClearance(n) {
    var c = new Float32Array(3 * n), C = P.collisions;
    for (var i = 0; i < n; i++) {
      var d = C.clearance[i];
      c.set(C.pair[i] >= 0 ? IN_COLLISION : d === null ? NOT_CHECKED : clearanceColour(1000 * d), 3 * i);
    }
    return c;
  }
  function drawPath() {
    var n = P.t.length, pos = new Float32Array(3 * n);
    // A loop, not Math.max.apply or a spread: those pass every sample as an argument, which overflows the
    // stack for long paths (~120k samples).
    var v = speeds(), vmax = 1e-9, vmaxAt = 0;
    for (var j = 0; j < v.length; j++) if (v[j] > vmax) { vmax = v[j]; vmaxAt = j; }
    var byMotion = new Float32Array(3 * n), bySpeed = new Float32Array(3 * n), near = [];
    for (var i = 0; i < n; i++) {
      pos.set(P.xyz[i], 3 * i);
      var mt = P.motion[i].toUpperCase();
      motionsSeen[mt] = true;
      byMotion.set(motionColour(mt), 3 * i);
      bySpeed.set(speedColour(v[i] / vmax), 3 * i);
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
    kv.maxSpeedSample = vmaxAt;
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
  // The legend of the colouring shown: its swatches, or its scale with units (a gradient drawn from the
  // colouring's own function, with the values at its ends and middle), and the marks that are always drawn.
  function css(c) { return 'rgb(' + c.map(function (x) { return Math.round(255 * x); }).join(',') + ')'; }
  function swatch(c, text) { return { colour: c, text: text }; }
  function scale(title, f, ticks, unit) {
    var stops = [0, 0.25, 0.5, 0.75, 1].map(function (x) { return css(f(x)); });
    return { title: title, gradient: 'linear-gradient(to right,' + stops.join(',') + ')', ticks: ticks, unit: unit,
             low: f(0), high: f(1) };
  }
  function legendOf(colouring) {
    var L = { colouring: colouring, swatches: [], scale: null };
    if (colouring === 'motion') {
      if (motionsSeen.PTP) L.swatches.push(swatch(motionColour('PTP'), 'PTP'));
      if (motionsSeen.LIN) L.swatches.push(swatch(motionColour('LIN'), 'LIN'));
      if (motionsSeen['']) L.swatches.push(swatch(motionColour(''), 'no motion type'));
    } else if (colouring === 'speed') {
      var v = kv.maxSpeed;
      L.scale = scale((P.kind === 'weld' ? 'TCP' : 'path') + ' speed', speedColour, ['0', (v / 2).toFixed(3), v.toFixed(3)], 'm/s');
    } else {
      L.scale = scale('least clearance', function (x) { return clearanceColour(x * CLEAR_MM); },
                      ['0', String(CLEAR_MM / 2), '\u2265 ' + CLEAR_MM], 'mm');
      L.swatches.push(swatch(IN_COLLISION, 'in collision'), swatch(NOT_CHECKED, 'no pair checked'));
    }
    L.swatches.push(swatch([1, 0.53, 0], 'marker: an axis within 10 % of a limit'));
    if (P.points.length) {
      L.swatches.push(swatch([1, 0.33, 0], 'weld seam (the move between two points)'), swatch([0.13, 0.13, 0.13], 'programmed point'));
      if (P.points.some(function (p) { return p.errata !== ''; })) L.swatches.push(swatch([0.8, 0, 0], 'point with errata'));
    }
    return L;
  }
  function showLegend(colouring) {
    var L = legendOf(colouring), box = document.getElementById('legend');
    box.textContent = '';
    if (L.scale) {
      var title = document.createElement('div');
      title.textContent = L.scale.title + ' (' + L.scale.unit + ')';
      var bar = document.createElement('div');
      bar.className = 'bar';
      bar.style.background = L.scale.gradient;
      var ticks = document.createElement('div');
      ticks.className = 'ticks';
      L.scale.ticks.forEach(function (t, i) {
        var span = document.createElement('span');
        span.textContent = t + (i === L.scale.ticks.length - 1 ? ' ' + L.scale.unit : '');
        ticks.appendChild(span);
      });
      box.appendChild(title); box.appendChild(bar); box.appendChild(ticks);
    }
    L.swatches.forEach(function (w) {
      var item = document.createElement('div'), mark = document.createElement('span');
      mark.className = 'swatch';
      mark.style.background = css(w.colour);
      item.appendChild(mark);
      item.appendChild(document.createTextNode(w.text));
      box.appendChild(item);
    });
    L.text = box.innerText || box.textContent;
    kv.legend = L;
  }

  // ---------------------------------------------------------------- point labels
  // HTML labels over the canvas, placed each frame so that no two overlap: each tries a few places around
  // its point (errata first, then in order) and is hidden when none is free; hovering a point shows its
  // label and description.
  var pointLabels = [];
  function addPointLabel(p) {
    var el = document.createElement('div'), flag = p.errata !== '';
    el.className = 'plabel' + (flag ? ' errata' : '');
    el.textContent = 'P' + p.index + (flag ? ' errata' : '');
    document.getElementById('labels').appendChild(el);
    pointLabels.push({ el: el, at: new THREE.Vector3(p.target[3], p.target[7], p.target[11]), flag: flag,
                       hover: 'P' + p.index + ' ' + p.motion + (p.description ? ': ' + p.description : '') +
                              (flag ? '\nerrata: ' + p.errata : ''), w: 0, h: 0 });
  }
  function overlaps(a, b) { return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h; }
  function placeLabels() {
    if (!pointLabels.length) return;
    var W = host.clientWidth, H = host.clientHeight, placed = [];
    var order = pointLabels.slice().sort(function (a, b) { return (b.flag ? 1 : 0) - (a.flag ? 1 : 0); });
    order.forEach(function (l) {
      if (!l.w) { l.el.style.display = 'block'; l.w = l.el.offsetWidth; l.h = l.el.offsetHeight; }
      var p = l.at.clone().project(camera), x = (p.x + 1) / 2 * W, y = (1 - p.y) / 2 * H, w = l.w, h = l.h;
      var tries = [[6, -h - 4], [6, 4], [-w - 6, -h - 4], [-w - 6, 4], [-w / 2, -h - 10], [-w / 2, 10],
                   [6, -2 * h - 8], [-w - 6, -2 * h - 8], [6, h + 8], [-w - 6, h + 8]];
      var spot = null;
      if (p.z < 1) {
        for (var k = 0; k < tries.length && !spot; k++) {
          var r = { x: x + tries[k][0], y: y + tries[k][1], w: w, h: h };
          if (r.x < 0 || r.y < 0 || r.x + w > W || r.y + h > H) continue;
          if (!placed.some(function (o) { return overlaps(r, o); })) spot = r;
        }
      }
      l.screen = { x: x, y: y };
      l.el.style.display = spot ? 'block' : 'none';
      if (spot) { l.el.style.left = spot.x + 'px'; l.el.style.top = spot.y + 'px'; placed.push(spot); }
    });
    kv.labelsShown = placed.length;
    kv.labelsHidden = pointLabels.length - placed.length;
  }
  function setupHover() {
    var tip = document.getElementById('hover');
    renderer.domElement.addEventListener('mousemove', function (e) {
      var box = renderer.domElement.getBoundingClientRect(), x = e.clientX - box.left, y = e.clientY - box.top, best = null, bd = 12;
      pointLabels.forEach(function (l) {
        var d = l.screen ? Math.hypot(l.screen.x - x, l.screen.y - y) : Infinity;
        if (d < bd) { bd = d; best = l; }
      });
      tip.style.display = best ? 'block' : 'none';
      if (best) { tip.textContent = best.hover; tip.style.left = (x + 14) + 'px'; tip.style.top = (y + 10) + 'px'; }
    });
    renderer.domElement.addEventListener('mouseleave', function () { tip.style.display = 'none'; });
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
      addPointLabel(p);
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
    setupHover();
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
    var menu = document.getElementById('colour');
    if (!motionsSeen.PTP && !motionsSeen.LIN) menu.removeChild(menu.querySelector('option[value=motion]'));  // a study
    if (P.collisions) {
      var option = document.createElement('option');
      option.value = 'clearance';
      option.textContent = 'clearance (red: in collision)';
      menu.appendChild(option);
    }
    var colourBy = function () {
      pathLine.geometry.attributes.color.array.set(pathColours[menu.value]);
      pathLine.geometry.attributes.color.needsUpdate = true;
      showLegend(menu.value);
      render();
    };
    menu.addEventListener('change', colourBy);
    colourBy();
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
      note('cell shape \'' + s.name + '\': mesh \'' + s.mesh + '\' is not drawn (drawn as a 0.1 m box)');
      return shapeObject({ kind: 'box', size: [0.1, 0.1, 0.1], origin: s.pose }, mat).holder;
    }
    return shapeObject({ kind: s.shape, size: s.size, radius: s.size[0], length: s.size[1], origin: s.pose }, mat).holder;
  }
  function addCellShape(s, parent, floor) {
    var colour = floor ? 0x99998a : 0x8c7a66;
    var mat = new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity: floor ? 0.25 : 0.6,
                                              side: THREE.DoubleSide, depthWrite: !floor });
    var o = cellShapeObject(s, mat);
    o.userData.floor = floor;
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
  // The points the home view must show: the corners of the box of every link mesh (visuals, sticks), of
  // the torch, of each cell object (not a floor: a 6 m square) and of each joint axis arrow shown, as drawn
  // now; the path's samples and the programmed points; the base's origin.
  function fitPoints() {
    scene.updateMatrixWorld(true);
    var objects = [], pts = [new THREE.Vector3(0, 0, 0)];
    Object.keys(linkMeshes).forEach(function (k) { objects = objects.concat(linkMeshes[k]); });
    if (torch) objects.push(torch);
    cellObjects.forEach(function (o) { if (!o.userData.floor) objects.push(o); });
    axisHelpers.forEach(function (o) { if (o.visible) objects.push(o); });
    objects.forEach(function (o) {
      var b = new THREE.Box3().setFromObject(o);
      if (b.isEmpty()) return;
      for (var k = 0; k < 8; k++)
        pts.push(new THREE.Vector3(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z));
    });
    if (P) {
      var step = Math.max(1, Math.floor(P.xyz.length / 2000));  // a long path: every step-th sample and the last
      for (var i = 0; i < P.xyz.length; i += step) pts.push(new THREE.Vector3(P.xyz[i][0], P.xyz[i][1], P.xyz[i][2]));
      var e = P.xyz[P.xyz.length - 1];
      if (e) pts.push(new THREE.Vector3(e[0], e[1], e[2]));
      P.points.forEach(function (p) { pts.push(new THREE.Vector3(p.target[3], p.target[7], p.target[11])); });
    }
    return pts;
  }
  function render() { renderer.render(scene, camera); placeLabels(); }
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
  var assumed = assumedLines();
  document.getElementById('assumedbox').style.display = assumed.length ? 'block' : 'none';
  document.getElementById('assumed').textContent = assumed.join('\n');
  update();
  resize();
  resetView();
  render();
  // Drawn again only when something changed (the mouse moved the camera, a slider, the animation): an idle
  // page costs no CPU (software WebGL redrawing every frame slowed the whole machine).
  var dirty = true;
  controls.addEventListener('change', function () { dirty = true; });
  window.addEventListener('resize', function () { dirty = true; });
  function loop(now) {
    step(now);
    if (dirty || anim.playing) { dirty = false; render(); }
    requestAnimationFrame(loop);
  }
  requestAnimationFrame(loop);
  var meshCount = 0;
  Object.keys(linkMeshes).forEach(function (k) { meshCount += linkMeshes[k].length; });
  kv.links = Object.keys(linkGroups).length;
  kv.linkMeshes = meshCount;
  kv.frames = frameHelpers.length;
  kv.jointAxes = axisHelpers.length;
  kv.collisionShapes = collisionObjects.length;
  kv.notes = notes;
  kv.stickLinks = stickLinks;
  kv.placeholderSticks = placeholders;
  kv.assumed = assumed;
  kv.camera = camera;
  kv.scene = scene;
  kv.resetView = function () { resetView(); render(); };
  // The camera f times as far from its target (the tests crowd the labels), and a point's screen position.
  kv.zoom = function (f) {
    camera.position.sub(controls.target).multiplyScalar(f).add(controls.target);
    controls.update();
    render();
  };
  kv.pointScreen = function (i) { var l = pointLabels[i]; return l && l.screen ? [l.screen.x, l.screen.y] : null; };
  kv.ready = true;
})();
