// The run report: a timeline slider over the run's samples, drawing the map
// (map.js) and the panels for the chosen time. Everything is in the file.
"use strict";

(function () {
  var data = JSON.parse(document.getElementById("report-data").textContent);
  var samples = data.samples, slider = document.getElementById("slider");
  function $(id) { return document.getElementById(id); }

  $("title").textContent = data.title;
  $("mode").textContent = String(data.summary.outcome || "");
  $("mode").className = "mode" + (data.summary.outcome === "cleared" ? "" : " ended");
  $("pushes-label").textContent = data.source === "control" ? "objects out" : "pushes";
  slider.max = String(samples.length - 1);

  Object.keys(data.summary).forEach(function (name) {
    var term = document.createElement("dt"), value = document.createElement("dd"), v = data.summary[name];
    term.textContent = name;
    value.textContent = typeof v === "number" && !Number.isInteger(v) ? v.toFixed(3) : String(v);
    $("summary").appendChild(term);
    $("summary").appendChild(value);
  });

  var items = data.events.map(function (event) {
    var item = document.createElement("li"), time = document.createElement("span");
    item.className = event.kind;
    time.className = "t";
    time.textContent = event.t.toFixed(1) + " s";
    item.appendChild(time);
    item.appendChild(document.createTextNode(event.text));
    item.addEventListener("click", function () { show(indexAt(event.t)); });
    $("events").appendChild(item);
    return {t: event.t, item: item};
  });

  // A heading in degrees within [-180, 180): the simulator does not wrap it.
  function headingDegrees(radians) {
    var degrees = radians * 180 / Math.PI;
    return ((degrees + 180) % 360 + 360) % 360 - 180;
  }

  function indexAt(t) {
    var index = 0;
    while (index + 1 < samples.length && samples[index + 1].t <= t) index++;
    return index;
  }

  function state(sample) {
    return {
      robot: {pose: sample.robot, lost: sample.lost, stale: false},
      objects: sample.objects.map(function (o) { return {id: o[0], position: [o[1], o[2]], radius: o[3], state: o[4]}; }),
      push: sample.push >= 0 ? data.pushes[sample.push] : null
    };
  }

  function show(index) {
    slider.value = String(index);
    var sample = samples[index], c = sample.counts;
    var trail = [];
    for (var i = 0; i <= index; i++) trail.push([samples[i].robot[0], samples[i].robot[1]]);
    TerracleanMap.draw($("map"), data.scenario, state(sample), {trajectory: trail});
    $("time").textContent = sample.t.toFixed(1) + " s of " + samples[samples.length - 1].t.toFixed(1) + " s";
    $("objects-left").textContent = String(c[0]);
    $("pushes").textContent = data.source === "control" ? String(c[2]) : c[2] + " done of " + c[1] + " begun, " + c[3] + " replans";
    $("state").textContent = sample.state || "–";
    $("reason").textContent = sample.reason || "–";
    $("robot").textContent = sample.robot[0].toFixed(3) + ", " + sample.robot[1].toFixed(3) + " m, " +
      headingDegrees(sample.robot[2]).toFixed(0) + "°" + (sample.lost ? " (lost)" : "");
    items.forEach(function (entry) { entry.item.style.opacity = entry.t <= sample.t + 1e-9 ? "1" : "0.4"; });
  }

  var timer = null;
  $("play").addEventListener("click", function () {
    if (timer) { clearInterval(timer); timer = null; $("play").textContent = "Play"; return; }
    if (Number(slider.value) >= samples.length - 1) show(0);
    $("play").textContent = "Pause";
    timer = setInterval(function () {
      var next = Number(slider.value) + 1;
      if (next >= samples.length) { clearInterval(timer); timer = null; $("play").textContent = "Play"; return; }
      show(next);
    }, 100);
  });
  slider.addEventListener("input", function () { show(Number(slider.value)); });
  show(0);
  window.reportReady = performance.now();
})();
