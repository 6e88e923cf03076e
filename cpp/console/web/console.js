// The live console: reads the server-sent event stream /events (docs/console.md),
// draws the map, shows the newest camera frame, fills the status panel and the
// event log, and sends the operator's actions with the run's token.
"use strict";

(function () {
  var token = new URLSearchParams(window.location.search).get("token") || "";
  var scene = null, latest = null, frameLoading = false, shownFrame = -1;
  // What the page has done, for tests and the bench: frames shown and their latency [ms].
  var stats = window.consoleStats = {statusMessages: 0, framesShown: 0, frameIndex: -1, frameSize: null, latencies: [], events: 0};

  function $(id) { return document.getElementById(id); }
  function fixed(value, digits) { return value === null || value === undefined ? "–" : Number(value).toFixed(digits); }
  // Sets an element's text only when it changes, so that an unchanged field costs the browser no layout.
  function show(id, text) {
    var element = $(id);
    if (element.textContent !== text) element.textContent = text;
  }

  $("control-note").textContent = token ? "control enabled for this run" : "view only: open the URL the program printed to control the robot";
  ["pause", "resume", "stop"].forEach(function (action) {
    $(action).disabled = !token;
    $(action).addEventListener("click", function () { send(action); });
  });

  function send(action) {
    fetch("api/" + action + "?token=" + encodeURIComponent(token), {method: "POST"})
      .then(function (response) { return response.json().then(function (body) { return [response.status, body]; }); })
      .then(function (answer) {
        $("control-note").textContent = answer[0] === 202 ? action + " sent" : action + " refused: " + answer[1].error;
      })
      .catch(function (error) { $("control-note").textContent = action + " failed: " + error; });
  }

  function showFrame(frame, received) {
    if (!frame || frame.index === shownFrame || frameLoading) return;
    frameLoading = true;
    var image = $("frame"), age = frame.age * 1000;
    image.onload = image.onerror = function (event) {
      frameLoading = false;
      if (event.type !== "load") return;
      shownFrame = frame.index;
      stats.framesShown += 1;
      stats.frameIndex = frame.index;
      stats.frameSize = [image.naturalWidth, image.naturalHeight];
      var latency = age + (performance.now() - received);
      stats.latencies.push(latency);
      if (stats.latencies.length > 1000) stats.latencies.shift();
      $("frame-index").textContent = String(frame.index);
      $("frame-latency").textContent = latency.toFixed(0) + " ms after capture";
    };
    image.src = "frame.jpg?index=" + frame.index;
  }

  function showStatus(status, received) {
    latest = status;
    stats.statusMessages += 1;
    var mode = $("mode");
    mode.textContent = status.mode + (status.outcome ? ": " + status.outcome : "");
    mode.className = "mode " + (status.outcome === "cleared" ? "running" : status.mode);
    var c = status.counts;
    show("objects-left", String(c.objects_left));
    show("pushes", c.pushes_succeeded + " done of " + c.pushes_attempted + " begun");
    show("replans", String(c.replans));
    show("state", status.state + (status.push ? " (" + status.push.kind + " " + status.push.object + ")" : ""));
    show("reason", status.reason || "–");
    show("loop", fixed(status.loop.period * 1000, 1) + " ms (median " + fixed(status.loop.median_period * 1000, 1) + " ms)");
    if (status.link) {
      var l = status.link;
      show("link", l.frames_ok + " frames ok, " + l.bad_crc + " bad CRC, " + l.sequence_lost + " lost; telemetry " + fixed(l.since_telemetry * 1000, 0) + " ms ago");
      show("telemetry", "battery " + fixed(l.battery, 2) + " V, wheels " + fixed(l.left_speed, 2) + " / " + fixed(l.right_speed, 2) + " m/s");
    } else {
      show("link", "simulated");
      show("telemetry", "–");
    }
    show("elapsed", fixed(status.elapsed, 1) + " s (run clock " + fixed(status.run_time, 1) + " s)");
    if (status.mode === "stopped" || status.mode === "ended") {
      ["pause", "resume", "stop"].forEach(function (action) { $(action).disabled = true; });
    }
    if (status.stop_acknowledged !== null) {
      show("control-note", "STOP " + (status.stop_acknowledged ? "acknowledged by the robot" : "sent; not acknowledged (the robot's watchdog stops it)"));
    }
    if (scene) TerracleanMap.draw($("map"), scene, status);
    showFrame(status.frame, received);
  }

  function addEvent(event) {
    stats.events += 1;
    var item = document.createElement("li");
    item.className = event.kind;
    var time = document.createElement("span");
    time.className = "t";
    time.textContent = Number(event.elapsed).toFixed(1) + " s";
    item.appendChild(time);
    item.appendChild(document.createTextNode(event.text));
    var list = $("events");
    list.insertBefore(item, list.firstChild);
    while (list.children.length > 300) list.removeChild(list.lastChild);
  }

  var source = new EventSource("events");
  source.onopen = function () { $("connection").textContent = "live"; };
  source.onerror = function () { $("connection").textContent = "disconnected; retrying"; };
  source.onmessage = function (message) {
    var received = performance.now(), data = JSON.parse(message.data);
    if (data.type === "scene") {
      scene = data.scenario;
      $("scenario").textContent = scene.name;
      $("camera-view").hidden = !data.camera;
      TerracleanMap.draw($("map"), scene, latest);
    } else if (data.type === "status") {
      showStatus(data, received);
    } else if (data.type === "event") {
      addEvent(data);
    }
  };
})();
