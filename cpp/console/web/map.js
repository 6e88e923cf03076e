// Draws a terraclean scene on a 2-D canvas in world coordinates (metres, y up):
// the territory and its boundary line, the objects with their ids, the robot's
// footprint and heading, the push under way, and a trajectory. Shared by the
// live console and the run report. No dependencies.
"use strict";

var TerracleanMap = (function () {
  var COLOURS = {
    floor: "#f4f1ea", line: "#222", seen: "#2f7d32", unseen: "#9e9e9e", hidden: "#8d6e63", gone: "#c8c8c8",
    robot: "#1565c0", lost: "#d32f2f", corridor: "rgba(255,160,0,0.25)", corridorEdge: "#ef6c00",
    path: "#c2185b", start: "#f9a825", target: "#e65100", trail: "rgba(21,101,192,0.45)"
  };

  function territoryPoints(territory) {
    if (territory.polygon) return territory.polygon;
    var c = territory.circle.center, r = territory.circle.radius, points = [];
    for (var i = 0; i < 72; i++) {
      var a = (2 * Math.PI * i) / 72;
      points.push([c[0] + r * Math.cos(a), c[1] + r * Math.sin(a)]);
    }
    return points;
  }

  // The transform that fits the territory (grown by `margin` metres) into the canvas.
  function fit(canvas, territory, margin) {
    var points = territoryPoints(territory), minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    points.forEach(function (p) {
      minX = Math.min(minX, p[0]); maxX = Math.max(maxX, p[0]);
      minY = Math.min(minY, p[1]); maxY = Math.max(maxY, p[1]);
    });
    minX -= margin; minY -= margin; maxX += margin; maxY += margin;
    var scale = Math.min(canvas.width / (maxX - minX), canvas.height / (maxY - minY));
    var offsetX = (canvas.width - scale * (maxX - minX)) / 2, offsetY = (canvas.height - scale * (maxY - minY)) / 2;
    return {
      scale: scale,
      px: function (p) { return [offsetX + (p[0] - minX) * scale, canvas.height - offsetY - (p[1] - minY) * scale]; }
    };
  }

  function polygon(ctx, view, points) {
    ctx.beginPath();
    points.forEach(function (p, i) {
      var q = view.px(p);
      if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
    });
    ctx.closePath();
  }

  function circle(ctx, view, center, radius) {
    var q = view.px(center);
    ctx.beginPath();
    ctx.arc(q[0], q[1], Math.max(1, radius * view.scale), 0, 2 * Math.PI);
  }

  function drawPush(ctx, view, push, objects, maneuverRadius) {
    var u = [Math.cos(push.direction), Math.sin(push.direction)], n = [-u[1], u[0]];
    var object = objects.filter(function (o) { return o.id === push.object; })[0];
    var c = object ? object.position : push.start;
    var corridor = push.corridor || {}, half = corridor.width / 2, L = corridor.length;
    var e = [c[0] + L * u[0], c[1] + L * u[1]];
    polygon(ctx, view, [[c[0] + half * n[0], c[1] + half * n[1]], [e[0] + half * n[0], e[1] + half * n[1]],
                        [e[0] - half * n[0], e[1] - half * n[1]], [c[0] - half * n[0], c[1] - half * n[1]]]);
    ctx.fillStyle = COLOURS.corridor; ctx.fill();
    ctx.strokeStyle = COLOURS.corridorEdge; ctx.lineWidth = 1.5; ctx.stroke();
    if (push.path && push.path.length > 1) {
      ctx.beginPath();
      push.path.forEach(function (p, i) { var q = view.px(p); if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
      ctx.strokeStyle = COLOURS.path; ctx.lineWidth = 2; ctx.setLineDash([6, 4]); ctx.stroke(); ctx.setLineDash([]);
    }
    circle(ctx, view, push.start, maneuverRadius);
    ctx.strokeStyle = COLOURS.start; ctx.lineWidth = 2; ctx.stroke();
    if (push.kind === "relocate" && push.object_final) {
      circle(ctx, view, push.object_final, 0.015);
      ctx.fillStyle = COLOURS.target; ctx.fill();
    }
  }

  function drawRobot(ctx, view, pose, footprint, lost, stale) {
    var x = pose[0], y = pose[1], h = pose[2], l = footprint.length / 2, w = footprint.width / 2;
    var cos = Math.cos(h), sin = Math.sin(h);
    var corner = function (a, b) { return [x + a * cos - b * sin, y + a * sin + b * cos]; };
    polygon(ctx, view, [corner(l, w), corner(-l, w), corner(-l, -w), corner(l, -w)]);
    ctx.fillStyle = lost ? "rgba(211,47,47,0.25)" : "rgba(21,101,192,0.25)"; ctx.fill();
    ctx.strokeStyle = lost ? COLOURS.lost : COLOURS.robot; ctx.lineWidth = 2;
    if (stale || lost) ctx.setLineDash([4, 3]);
    ctx.stroke(); ctx.setLineDash([]);
    var from = view.px([x, y]), to = view.px(corner(l * 1.4, 0));
    ctx.beginPath(); ctx.moveTo(from[0], from[1]); ctx.lineTo(to[0], to[1]); ctx.stroke();
  }

  // scene: a terraclean-scenario document; state: {robot: {pose, lost, stale}, objects: [{id, position,
  // radius, state}], push}; extra: {trajectory: [[x, y], ...]}.
  function draw(canvas, scene, state, extra) {
    var ctx = canvas.getContext("2d"), lineWidth = scene.line_width || 0.05;
    var view = fit(canvas, scene.territory, lineWidth + 0.1);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    var outline = territoryPoints(scene.territory);
    polygon(ctx, view, outline);
    ctx.fillStyle = COLOURS.floor; ctx.fill();
    ctx.strokeStyle = COLOURS.line; ctx.lineWidth = Math.max(2, lineWidth * view.scale); ctx.stroke();
    if (!state) return view;
    var robot = scene.robot || {}, footprint = robot.footprint || {length: 0.15, width: 0.13};
    if (state.push) drawPush(ctx, view, state.push, state.objects || [], robot.maneuver_radius || 0.11);
    if (extra && extra.trajectory && extra.trajectory.length > 1) {
      ctx.beginPath();
      extra.trajectory.forEach(function (p, i) { var q = view.px(p); if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
      ctx.strokeStyle = COLOURS.trail; ctx.lineWidth = 1.5; ctx.stroke();
    }
    ctx.font = "12px sans-serif"; ctx.textAlign = "center";
    (state.objects || []).forEach(function (object) {
      circle(ctx, view, object.position, object.radius);
      var colour = COLOURS[object.state] || COLOURS.seen;
      ctx.fillStyle = colour; ctx.globalAlpha = object.state === "seen" ? 0.85 : 0.45; ctx.fill(); ctx.globalAlpha = 1;
      if (object.state !== "seen") { ctx.setLineDash([3, 3]); ctx.strokeStyle = colour; ctx.lineWidth = 1.5; ctx.stroke(); ctx.setLineDash([]); }
      var q = view.px(object.position);
      ctx.fillStyle = "#111"; ctx.fillText(object.id, q[0], q[1] - object.radius * view.scale - 3);
    });
    if (state.robot) drawRobot(ctx, view, state.robot.pose, footprint, state.robot.lost, state.robot.stale);
    return view;
  }

  return {draw: draw, colours: COLOURS};
})();
