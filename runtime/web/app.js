// The designer page: sliders → POST /api/analyse → plot, headline, speed check and side
// view; the checked speed → POST /api/simulate → the motion after a push; the design form →
// POST /api/design. The server answers in SI units (m, m/s, deg,
// kg); the page shows mm, km/h and degrees.
"use strict";

const KMH_PER_MPS = 3.6;
/// The analysis covers 0 to 20 m/s: a stable range beyond is open, and a wanted capsize
/// speed must be below it.
const ANALYSED_KMH = 72;
const LABEL_FONT = "12px system-ui, sans-serif";
const SPEED_UNITS = { "km/h": 1 / 3.6, "m/s": 1, "mph": 0.44704 };

// How each adjustable input is shown: SI value × factor = value on the slider. The steps
// divide the bounds and the original values, so the sliders can show those exactly.
const INPUT_VIEW = {
  trail: {
    label: "Trail", unit: "mm", factor: 1000, step: 0.1, digits: 1,
    hint: "How far the tyre touches the ground behind where the steering axis meets it.",
  },
  head_tube_angle_deg: {
    label: "Head tube angle", unit: "°", factor: 1, step: 0.1, digits: 1,
    hint: "Steepness of the steering axis; 90° would be upright.",
  },
  front_wheel_diameter: {
    label: "Front wheel diameter", unit: "mm", factor: 1000, step: 0.5, digits: 1,
    hint: "Outer diameter of the front tyre.",
  },
  wheelbase: {
    label: "Wheelbase", unit: "mm", factor: 1000, step: 0.1, digits: 1,
    hint: "Distance between the two tyres' contact points.",
  },
  rider_mass: {
    label: "Rider mass", unit: "kg", factor: 1, step: 1, digits: 0,
    hint: "The rider's size and posture stay the same.",
  },
};

const ADJUSTABLE = "";  // value of the picker's option for the adjustable bicycle

const state = {
  inputs: [],          // from GET /api/bicycles: name, unit, min, max, value (SI)
  original: null,      // side view of the unchanged adjustable bicycle
  current: null,       // last answer of /api/analyse
  push: null,          // last answer of /api/simulate
  inFlight: false,
  pending: false,
  changedAt: 0,
};

const $ = (id) => document.getElementById(id);

async function api(path, body) {
  const options = body === undefined ? {} : {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body),
  };
  const response = await fetch(path, options);
  const data = await response.json();
  if (!response.ok) throw new Error(data.error || response.statusText);
  return data;
}

const kmh = (mps) => (mps * KMH_PER_MPS).toFixed(1);
const speedText = (mps) => `${kmh(mps)} km/h (${mps.toFixed(2)} m/s)`;
/// A stable range `[low, high]` (m/s; `high` null when open) as "from A km/h to B km/h".
const rangeKmh = ([low, high]) => `from ${kmh(low)} km/h` + (high === null ? " upwards" : ` to ${kmh(high)} km/h`);
const isAdjustable = () => $("bicycle").value === ADJUSTABLE;

// ---- controls -------------------------------------------------------------------------

function buildControls(library) {
  state.inputs = library.geometry.inputs;
  const picker = $("bicycle");
  picker.add(new Option("Adjustable road bicycle with rider", ADJUSTABLE));
  const measured = document.createElement("optgroup");
  measured.label = "Measured bicycles (shape fixed)";
  for (const bicycle of library.bicycles) {
    const option = new Option(bicycle.name, bicycle.name);
    option.title = bicycle.description;
    measured.append(option);
  }
  picker.append(measured);

  for (const input of state.inputs) {
    const view = INPUT_VIEW[input.name];
    const wrapper = document.createElement("div");
    wrapper.className = "slider";
    wrapper.innerHTML = `
      <div class="top"><label for="slider-${input.name}">${view.label}</label>
      <output id="value-${input.name}"></output></div>
      <input type="range" id="slider-${input.name}"
        min="${input.min * view.factor}" max="${input.max * view.factor}" step="${view.step}">
      <div class="hint">${view.hint}</div>`;
    $("sliders").append(wrapper);
    const slider = wrapper.querySelector("input");
    slider.addEventListener("input", () => { showSliderValue(input.name); requestAnalysis(); });

    if (input.name !== "rider_mass") {
      const box = document.createElement("label");
      box.innerHTML = `<input type="checkbox" name="vary" value="${input.name}" checked> ${view.label.toLowerCase()}`;
      $("vary").append(box);
    }
  }
  setSlidersToOriginal();
}

function setSlider(name, siValue) {
  $(`slider-${name}`).value = siValue * INPUT_VIEW[name].factor;
  showSliderValue(name);
}

function showSliderValue(name) {
  const view = INPUT_VIEW[name];
  const slider = $(`slider-${name}`);
  $(`value-${name}`).textContent =
    slider.disabled && name === "rider_mass" ? "not adjustable" : `${Number(slider.value).toFixed(view.digits)} ${view.unit}`;
}

function setSlidersToOriginal() {
  for (const input of state.inputs) setSlider(input.name, input.value);
}

/// The geometry changes the sliders describe, in SI units.
function geometryChanges() {
  const changes = {};
  for (const input of state.inputs) {
    // Rounded to 12 digits so that 60.2 mm is sent as 0.0602 m, not 0.060200000000000004 m.
    const value = Number($(`slider-${input.name}`).value) / INPUT_VIEW[input.name].factor;
    changes[input.name] = Number(value.toPrecision(12));
  }
  return changes;
}

function onBicycleChange() {
  const adjustable = isAdjustable();
  for (const input of state.inputs) {
    const slider = $(`slider-${input.name}`);
    slider.disabled = !adjustable;
    slider.closest(".slider").classList.toggle("disabled", !adjustable);
  }
  $("reset").disabled = !adjustable;
  for (const element of $("design-form").elements) element.disabled = !adjustable;
  $("design-result").textContent = "";
  $("design-note").textContent = adjustable
    ? "It changes the ticked parts as little as possible, within realistic limits."
    : "Choose the adjustable bicycle to have one designed.";
  if (adjustable) setSlidersToOriginal();
  $("bicycle-note").textContent = adjustable
    ? "A 1982 steel road bicycle with a 70 kg rider (Moore & Hubbard 2008). Move the sliders to reshape it."
    : `${$("bicycle").selectedOptions[0].title}. Measured bicycles keep their shape: the sliders show ` +
      "their values; choose the adjustable bicycle to reshape one.";
  requestAnalysis();
}

// ---- analysis -------------------------------------------------------------------------

function analysisRequest() {
  const maxSpeed = Number($("max-speed").value);
  const bicycle = isAdjustable() ? { geometry: geometryChanges() } : { bicycle: $("bicycle").value };
  const speed = checkSpeed();
  return speed === null ? { ...bicycle, max_speed: maxSpeed } : { ...bicycle, max_speed: maxSpeed, check_speed: speed };
}

// At most one request in flight; changes made meanwhile are sent together when it returns,
// so the plot follows a moving slider without queueing stale requests.
function requestAnalysis() {
  state.changedAt = performance.now();
  if (state.inFlight) {
    state.pending = true;
    return;
  }
  runAnalysis();
}

async function runAnalysis() {
  state.inFlight = true;
  state.pending = false;
  const changedAt = state.changedAt;
  const request = analysisRequest();
  try {
    const result = await api("/api/analyse", request);
    state.current = result;
    if (!request.geometry) showMeasuredShape(result.side_view);
    render();
    showStale(false);
    setStatus(result.warnings.length ? `Note: ${result.warnings.join("; ")}` : "");
    const plot = $("plot");
    plot.dataset.updateMs = (performance.now() - changedAt).toFixed(1);
    plot.dataset.request = JSON.stringify(request);
    runPush();
  } catch (error) {
    showStale(true);
    setStatus(`This shape cannot be analysed: ${error.message}`, true);
  } finally {
    state.inFlight = false;
    if (state.pending) runAnalysis();
  }
}

/// A measured bicycle's values on the (disabled) sliders.
function showMeasuredShape(view) {
  setSlider("trail", view.trail);
  setSlider("head_tube_angle_deg", 90 - (view.steer_axis_tilt * 180) / Math.PI);
  setSlider("front_wheel_diameter", 2 * view.front_wheel_radius);
  setSlider("wheelbase", view.wheelbase);
  showSliderValue("rider_mass");
}

/// Greys out the answers while they belong to an earlier shape than the sliders show.
function showStale(stale) {
  for (const id of ["range-text", "plot", "side-view", "check-answer", "push-plot", "push-answer"]) {
    $(id).classList.toggle("stale", stale);
  }
}

function setStatus(message, isError = false) {
  $("status").textContent = message;
  $("status").classList.toggle("error", isError);
}

function render() {
  const result = state.current;
  if (!result) return;
  renderHeadline(result.stability, result.uncertainty);
  renderCheck();
  renderRiderEffort();
  drawPlot(result);
  drawSideView(result.side_view);
  if (state.push) drawPush(state.push);
}

function renderHeadline(stability, uncertainty) {
  const text = $("range-text");
  const range = stability.stable_range;
  text.dataset.weaveSpeed = stability.weave_speed ?? "";
  text.dataset.capsizeSpeed = stability.capsize_speed ?? "";
  if (!range) {
    text.textContent = `Ridden hands-free, it does not balance itself at any speed up to ${ANALYSED_KMH} km/h.`;
    return;
  }
  const [low, high] = range;
  // "± 0.2" after a speed whose measured parameters carry an uncertainty (km/h, one std).
  const band = (std) => (std ? `<span class="band"> ± ${kmh(std)}</span>` : "");
  const upper = high === null
    ? `beyond ${ANALYSED_KMH} km/h`
    : `<span id="capsize-kmh">${kmh(high)}</span>${band(uncertainty?.capsize_speed_std)} km/h`;
  text.innerHTML =
    `Ridden hands-free, it balances itself from <span class="speeds"><span id="weave-kmh">${kmh(low)}</span>` +
    `${band(uncertainty?.weave_speed_std)} km/h to ${upper}</span>.`;
  const analysedMps = ANALYSED_KMH / KMH_PER_MPS;
  text.title = `${low.toFixed(3)} m/s to ${high === null ? `beyond ${analysedMps} m/s` : `${high.toFixed(3)} m/s`}`;
}

// ---- speed check ----------------------------------------------------------------------

/// The speed typed in the speed check (m/s), or null.
function checkSpeed() {
  const field = $("check-speed");
  const typed = Number(field.value);
  return field.value !== "" && Number.isFinite(typed) && typed >= 0 ? typed * SPEED_UNITS[$("check-unit").value] : null;
}

function renderCheck() {
  const answer = $("check-answer");
  const speed = checkSpeed();
  const result = state.current;
  answer.className = "answer";
  delete answer.dataset.selfStable;
  if (!result || speed === null) {
    answer.textContent = "Type a speed.";
    return;
  }
  // The server decides; until its answer for this speed arrives, nothing is claimed.
  const verdict = result.speed_check;
  if (!verdict || verdict.speed !== speed) {
    answer.textContent = "Checking…";
    return;
  }
  const stability = result.stability;
  const stable = verdict.self_stable;
  const at = `${$("check-speed").value} ${$("check-unit").value}`;
  let text;
  if (stable) {
    text = `Yes: at ${at} it balances itself.`;
  } else if (verdict.below_weave_by !== null) {
    text = `No: ${at} is ${kmh(verdict.below_weave_by)} km/h too slow; ` +
      `it balances itself from ${speedText(stability.weave_speed)}.`;
  } else if (verdict.above_capsize_by !== null) {
    text = `No: ${at} is above ${speedText(stability.capsize_speed)}, where it starts to fall ` +
      "slowly to one side (capsize) unless the rider steers.";
  } else {
    text = `No: at ${at} it does not balance itself.`;
  }
  answer.textContent = text;
  answer.classList.add(stable ? "yes" : "no");
  answer.dataset.selfStable = stable;
  answer.dataset.speed = verdict.speed;
}

/// The least lean-rate feedback to the steer torque that balances the bicycle at the checked
/// speed (steer torque = −K × lean rate), as the server found it.
function renderRiderEffort() {
  const panel = $("rider-effort");
  const effort = state.current && state.current.rider_effort;
  delete panel.dataset.leastGain;
  if (!effort || effort.speed !== checkSpeed()) {
    panel.textContent = "";
    return;
  }
  const at = `${$("check-speed").value} ${$("check-unit").value}`;
  const gain = effort.least_gain;
  panel.dataset.leastGain = gain === null ? "none" : String(gain);
  if (gain === null) {
    panel.textContent = `At ${at} no feedback of the lean rate to the steer torque balances it.`;
  } else if (gain === 0) {
    panel.textContent = `At ${at} the rider need not steer: it balances itself.`;
  } else {
    panel.textContent = `At ${at} the rider must steer with at least ${Math.abs(gain).toFixed(2)} N·m per rad/s ` +
      `of lean rate, ${gain < 0 ? "into" : "against"} the lean (${effort.input} = −K·${effort.state}, ` +
      `K = ${gain.toFixed(2)}).`;
  }
}

// ---- push ------------------------------------------------------------------------------

const PUSH = { leanRate: 0.5, duration: 10 };  // rad/s, s
const SETTLED_LEAN = Math.PI / 180;            // rad: upright again below 1°
let pushRequests = 0;

/// Simulates a push at the checked speed; only the latest request's answer is shown.
async function runPush() {
  const speed = checkSpeed();
  const answer = $("push-answer");
  if (speed === null) {
    answer.textContent = "Type a speed in step 3.";
    return;
  }
  const { max_speed: _, check_speed: __, ...bicycle } = analysisRequest();
  const request = { ...bicycle, speed, lean_rate: PUSH.leanRate, duration: PUSH.duration };
  const id = ++pushRequests;
  try {
    const result = await api("/api/simulate", request);
    if (id !== pushRequests) return;
    state.push = result;
    drawPush(result);
    renderPush(result, speed);
    $("push-plot").dataset.request = JSON.stringify(request);
  } catch (error) {
    if (id !== pushRequests) return;
    answer.className = "answer";
    answer.textContent = `No simulation for this speed: ${error.message}`;
  }
}

function renderPush(result, speed) {
  const answer = $("push-answer");
  const summary = result.summary;
  const at = `${kmh(speed)} km/h`;
  answer.className = "answer";
  answer.dataset.fellOver = summary.fell_over;
  if (summary.fell_over) {
    answer.textContent = `At ${at} it falls over ${summary.fall_time.toFixed(1)} s after the push.`;
    answer.classList.add("no");
    return;
  }
  const lean = result.lean;
  let last = lean.length;
  while (last > 0 && Math.abs(lean[last - 1]) < SETTLED_LEAN) last--;
  if (last < lean.length) {
    answer.textContent = `At ${at} it rights itself: ${result.t[last].toFixed(1)} s after the push ` +
      "it leans less than 1° and stays so.";
    answer.classList.add("yes");
  } else {
    answer.textContent = `At ${at} it has not fallen after ${PUSH.duration} s, but it is still leaning.`;
  }
}

function drawPush(result) {
  const { context: g, width, height } = context2d($("push-plot"));
  const margin = { left: 56, right: 14, top: 16, bottom: 40 };
  const degrees = (rad) => (rad * 180) / Math.PI;
  const top = Math.max(5, ...result.lean.map((v) => Math.abs(degrees(v))), ...result.steer.map((v) => Math.abs(degrees(v))));
  const x = (t) => margin.left + ((width - margin.left - margin.right) * t) / PUSH.duration;
  const y = (deg) => margin.top + ((height - margin.top - margin.bottom) * (top - deg)) / (2 * top);
  const styles = getComputedStyle(document.documentElement);
  const color = (name) => styles.getPropertyValue(name).trim();
  g.strokeStyle = "#d6dde4";
  g.fillStyle = color("--muted");
  g.lineWidth = 1;
  g.font = LABEL_FONT;
  g.textAlign = "center";
  for (let t = 0; t <= PUSH.duration; t += 2) {
    line(g, [x(t), margin.top], [x(t), y(-top)]);
    g.fillText(String(t), x(t), height - margin.bottom + 16);
  }
  g.fillText("time after the push (s)", (margin.left + width - margin.right) / 2, height - 6);
  g.textAlign = "right";
  const step = top > 40 ? 20 : top > 20 ? 10 : 5;
  for (let deg = -Math.floor(top / step) * step; deg <= top; deg += step) {
    line(g, [margin.left, y(deg)], [width - margin.right, y(deg)]);
    g.fillText(`${deg}°`, margin.left - 6, y(deg) + 4);
  }
  g.strokeStyle = color("--ink");
  line(g, [margin.left, y(0)], [width - margin.right, y(0)]);
  const series = [["lean", result.lean, color("--decay")], ["steer", result.steer, "#e08a00"]];
  for (const [name, values, ink] of series) {
    g.strokeStyle = ink;
    g.lineWidth = 2;
    g.beginPath();
    values.forEach((v, k) => (k ? g.lineTo : g.moveTo).call(g, x(result.t[k]), y(degrees(v))));
    g.stroke();
    g.fillStyle = ink;
    g.textAlign = "right";
    g.fillText(name, width - margin.right - 8 - (name === "lean" ? 48 : 0), margin.top + 12);
  }
  g.lineWidth = 1;
}

// ---- plot -----------------------------------------------------------------------------

/// A canvas's 2D context in CSS pixels, its backing store sized for the screen; the
/// canvas's width and height attributes in the page fix its aspect ratio.
function context2d(canvas) {
  if (!canvas.dataset.aspect) canvas.dataset.aspect = canvas.height / canvas.width;
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = Math.round(width * Number(canvas.dataset.aspect));
  canvas.style.height = `${height}px`;
  const [backingWidth, backingHeight] = [Math.round(width * ratio), Math.round(height * ratio)];
  if (canvas.width !== backingWidth || canvas.height !== backingHeight) {
    canvas.width = backingWidth;
    canvas.height = backingHeight;
  }
  const context = canvas.getContext("2d");
  context.setTransform(ratio, 0, 0, ratio, 0, 0);
  context.clearRect(0, 0, width, height);
  return { context, width, height };
}

const GROWTH_LIMIT = 10;  // 1/s: the plot's vertical range is ±GROWTH_LIMIT

function drawPlot(result) {
  const { context: g, width, height } = context2d($("plot"));
  const margin = { left: 56, right: 14, top: 26, bottom: 44 };
  const speeds = result.speeds;
  const maxSpeed = speeds[speeds.length - 1];
  const x = (v) => margin.left + ((width - margin.left - margin.right) * v) / maxSpeed;
  const y = (rate) => margin.top + ((height - margin.top - margin.bottom) * (GROWTH_LIMIT - rate)) / (2 * GROWTH_LIMIT);
  const styles = getComputedStyle(document.documentElement);
  const color = (name) => styles.getPropertyValue(name).trim();

  // The self-stable speeds as a band.
  g.fillStyle = "rgba(46, 157, 87, 0.16)";
  for (const [low, high] of result.stability.stable_intervals) {
    if (low >= maxSpeed) continue;
    g.fillRect(x(low), margin.top, x(Math.min(high, maxSpeed)) - x(low), y(-GROWTH_LIMIT) - margin.top);
  }

  // Axes, grid and labels.
  g.strokeStyle = "#d6dde4";
  g.fillStyle = color("--muted");
  g.lineWidth = 1;
  g.font = LABEL_FONT;
  g.textAlign = "center";
  const kmhStep = maxSpeed > 10 ? 10 : 5;
  for (let speed = 0; speed <= maxSpeed * KMH_PER_MPS + 1e-9; speed += kmhStep) {
    const px = x(speed / KMH_PER_MPS);
    line(g, [px, margin.top], [px, y(-GROWTH_LIMIT)]);
    g.fillText(String(speed), px, height - margin.bottom + 16);
  }
  g.fillText("speed (km/h)", (margin.left + width - margin.right) / 2, height - 8);
  g.textAlign = "right";
  for (let rate = -GROWTH_LIMIT; rate <= GROWTH_LIMIT; rate += 5) {
    line(g, [margin.left, y(rate)], [width - margin.right, y(rate)]);
    g.fillText(String(rate), margin.left - 6, y(rate) + 4);
  }
  g.save();
  g.translate(14, (margin.top + y(-GROWTH_LIMIT)) / 2);
  g.rotate(-Math.PI / 2);
  g.textAlign = "center";
  g.fillText("growth rate (1/s)", 0, 0);
  g.restore();
  g.strokeStyle = color("--ink");
  line(g, [margin.left, y(0)], [width - margin.right, y(0)]);

  // The real parts of the eigenvalues, red where they grow.
  for (let k = 0; k < speeds.length; k++) {
    for (const [real] of result.eigenvalues[k]) {
      if (Math.abs(real) > GROWTH_LIMIT) continue;
      g.fillStyle = real > 0 ? color("--grow") : color("--decay");
      g.fillRect(x(speeds[k]) - 1.2, y(real) - 1.2, 2.4, 2.4);
    }
  }

  // The critical speeds and the checked speed.
  const stability = result.stability;
  // Their uncertainty bands (± one standard uncertainty), where the parameters carry one.
  const uncertainty = result.uncertainty;
  g.fillStyle = "rgba(46, 157, 87, 0.22)";
  for (const [speed, std] of [
    [stability.weave_speed, uncertainty?.weave_speed_std],
    [stability.capsize_speed, uncertainty?.capsize_speed_std],
  ]) {
    if (speed === null || !std || speed - std > maxSpeed) continue;
    const [from, to] = [x(Math.max(speed - std, 0)), x(Math.min(speed + std, maxSpeed))];
    g.fillRect(from, margin.top, to - from, y(-GROWTH_LIMIT) - margin.top);
  }
  // Labels: the weave speed's to the left of its line, the capsize speed's to the right,
  // the checked speed's at the bottom.
  const marks = [
    { speed: stability.weave_speed, label: "weave speed", ink: color("--stable"), align: "right", at: margin.top - 8 },
    { speed: stability.capsize_speed, label: "capsize speed", ink: color("--stable"), align: "left", at: margin.top - 8 },
    { speed: checkSpeed(), label: "your speed", ink: "#e08a00", align: "left", at: y(-GROWTH_LIMIT) - 6 },
  ];
  for (const { speed, label, ink, align, at } of marks) {
    if (speed === null || speed > maxSpeed) continue;
    const checked = label === "your speed";
    g.strokeStyle = ink;
    g.fillStyle = ink;
    g.setLineDash(checked ? [] : [5, 4]);
    g.lineWidth = checked ? 2 : 1.5;
    line(g, [x(speed), margin.top], [x(speed), y(-GROWTH_LIMIT)]);
    g.setLineDash([]);
    g.textAlign = align;
    g.fillText(`${label} ${kmh(speed)} km/h`, x(speed) + (align === "left" ? 4 : -4), at);
  }
  g.lineWidth = 1;
}

// ---- side view ------------------------------------------------------------------------

// Segments between geometry points, drawn as the frame, the fork and bars, and the rider.
const FRAME = [
  ["rear_hub", "bottom_bracket"], ["rear_hub", "seat_cluster"], ["bottom_bracket", "hip"],
  ["bottom_bracket", "fork_crown"], ["seat_cluster", "head_tube_top"], ["fork_crown", "head_tube_top"],
];
const FORK = [["front_hub", "fork_crown"], ["fork_crown", "handlebar_centre"], ["handlebar_left_end", "left_hand"]];
const RIDER = [
  ["bottom_bracket", "knee"], ["knee", "hip"], ["hip", "shoulder_mid"],
  ["left_shoulder", "left_elbow"], ["left_elbow", "left_hand"],
];

// The part of the side (x forward from the rear contact, z up; m) that the view shows: the
// same for every bicycle, so that a change of shape is seen as a change, not a rescale.
const SIDE_WINDOW = { left: -0.5, right: 1.9, bottom: -0.1, top: 1.65 };

function drawSideView(view) {
  const { context: g, width, height } = context2d($("side-view"));
  const scale = Math.min(
    width / (SIDE_WINDOW.right - SIDE_WINDOW.left),
    height / (SIDE_WINDOW.top - SIDE_WINDOW.bottom),
  );
  const left = (width - (SIDE_WINDOW.right - SIDE_WINDOW.left) * scale) / 2 - SIDE_WINDOW.left * scale;
  const ground = height + SIDE_WINDOW.bottom * scale;
  const px = ([x, z]) => [left + x * scale, ground - z * scale];

  g.strokeStyle = "#9aa6b2";
  g.lineWidth = 1;
  line(g, [0, ground], [width, ground]);

  const adjustable = view.geometry !== null;
  if (adjustable && state.original) drawBicycle(g, state.original, px, scale, true);
  drawBicycle(g, view, px, scale, false);
  $("side-note").textContent = adjustable
    ? "Grey: the original shape. Orange: the steering axis, and the trail between where it meets " +
      "the ground and where the tyre touches it."
    : "Measured bicycle: only its wheels, its steering axis (orange) and the centres of mass (●) of " +
      "its frame (with the rider, if any) and of its fork and handlebar are known.";
}

function line(g, from, to) {
  g.beginPath(); g.moveTo(...from); g.lineTo(...to); g.stroke();
}

function circle(g, [cx, cy], radius) {
  g.beginPath(); g.arc(cx, cy, radius, 0, 2 * Math.PI); g.stroke();
}

function drawBicycle(g, view, px, scale, ghost) {
  const ink = ghost ? "#c9d1d9" : "#1d2630";
  const axisInk = "#e08a00";
  g.lineCap = "round";
  g.strokeStyle = ink;
  g.lineWidth = 2.5;
  const rearHub = [0, view.rear_wheel_radius];
  const frontHub = [view.wheelbase, view.front_wheel_radius];
  circle(g, px(rearHub), view.rear_wheel_radius * scale);
  circle(g, px(frontHub), view.front_wheel_radius * scale);

  // The steering axis from its ground point, the trail ahead of the front contact.
  const tilt = view.steer_axis_tilt;
  const foot = [view.wheelbase + view.trail, 0];
  const onAxis = (length) => [foot[0] - length * Math.sin(tilt), length * Math.cos(tilt)];
  if (!ghost) {
    g.strokeStyle = axisInk;
    g.setLineDash([6, 5]);
    g.lineWidth = 1.5;
    line(g, px(foot), px(onAxis(1.15)));
    g.setLineDash([]);
    g.lineWidth = 4;
    line(g, px([view.wheelbase, 0]), px(foot));
    g.fillStyle = axisInk;
    g.font = LABEL_FONT;
    g.textAlign = "left";
    g.fillText("trail", px(foot)[0] + 6, px(foot)[1] + 14);
  }

  g.strokeStyle = ink;
  g.lineWidth = 3;
  const geometry = view.geometry;
  if (geometry === null) {
    // Only the mass centres are known: a frame from the rear hub to the steering axis.
    const head = onAxis(2 * view.front_wheel_radius + 0.2);
    line(g, px(rearHub), px(head));
    line(g, px(frontHub), px(head));
    g.fillStyle = ink;
    g.font = LABEL_FONT;
    const centres = [[view.rear_frame_centre, "frame", "right"], [view.front_frame_centre, "fork and bars", "left"]];
    for (const [centre, label, align] of centres) {
      const [cx, cy] = px(centre);
      g.beginPath(); g.arc(cx, cy, 5, 0, 2 * Math.PI); g.fill();
      g.textAlign = align;
      g.fillText(label, cx + (align === "left" ? 9 : -9), cy + 4);
    }
    return;
  }
  const point = (name) => px(geometry.points[name]);
  for (const [from, to] of [...FRAME, ...FORK]) line(g, point(from), point(to));
  g.strokeStyle = ghost ? "#dde3e8" : "#7a8793";
  g.lineWidth = ghost ? 5 : 7;
  for (const [from, to] of RIDER) line(g, point(from), point(to));
  g.lineWidth = 3;
  circle(g, point("head_centre"), geometry.head_radius * scale);
}

// ---- inverse design -------------------------------------------------------------------

async function design(event) {
  event.preventDefault();
  const result = $("design-result");
  const weave = Number($("weave-below").value);
  const capsizeText = $("capsize-above").value;
  const capsize = Number(capsizeText);
  const vary = [...document.querySelectorAll('input[name="vary"]:checked')].map((box) => box.value);
  const problem =
    !(weave > 0) ? "Type the first speed, above 0 km/h." :
    capsizeText !== "" && !(capsize > weave) ? "The second speed must be higher than the first." :
    capsizeText !== "" && !(capsize < ANALYSED_KMH) ? `The second speed must be below ${ANALYSED_KMH} km/h.` :
    !vary.length ? "Tick at least one part it may change." : null;
  if (problem) {
    showDesignFailure(problem);
    return;
  }
  const request = { geometry: geometryChanges(), weave_below: weave / KMH_PER_MPS, vary };
  if (capsizeText !== "") request.capsize_above = capsize / KMH_PER_MPS;
  $("design-button").disabled = true;
  result.textContent = "Searching…";
  try {
    showDesign(await api("/api/design", request));
  } catch (error) {
    showDesignFailure(error.message);
  } finally {
    $("design-button").disabled = false;
  }
}

function showDesignFailure(text) {
  const message = document.createElement("p");
  message.className = "failed";
  message.textContent = text;
  $("design-result").replaceChildren(message);
}

function showDesign(answer) {
  const result = $("design-result");
  const outcome = answer.outcome;
  result.innerHTML = "";
  const paragraph = (text, className) => {
    const p = document.createElement("p");
    p.textContent = text;
    if (className) p.className = className;
    result.append(p);
  };
  if (outcome.result === "already_met") {
    paragraph("It already does that: nothing to change.");
    return;
  }
  if (outcome.result === "no_design_within_bounds") {
    paragraph("No shape within realistic limits does that.", "failed");
    if (outcome.closest) paragraph(`The closest found balances itself ${rangeKmh(outcome.closest.stability.stable_range)}.`);
    return;
  }
  paragraph("The smallest change that does it:");
  const table = document.createElement("table");
  for (const input of outcome.inputs) {
    const view = INPUT_VIEW[input.input];
    const row = table.insertRow();
    const cells = [
      view.label,
      `${(input.original * view.factor).toFixed(view.digits)} → ${(input.designed * view.factor).toFixed(view.digits)} ${view.unit}`,
    ];
    for (const text of cells) row.insertCell().textContent = text;
  }
  result.append(table);
  paragraph(`Then it balances itself ${rangeKmh(outcome.stability.stable_range)}.`);
  const apply = document.createElement("button");
  apply.type = "button";
  apply.className = "secondary";
  apply.textContent = "Use this shape";
  apply.addEventListener("click", () => {
    for (const input of outcome.inputs) setSlider(input.input, input.designed);
    requestAnalysis();
  });
  result.append(apply);
}

// ---- start ----------------------------------------------------------------------------

async function start() {
  try {
    buildControls(await api("/api/bicycles"));
    state.original = (await api("/api/analyse", {})).side_view;
  } catch (error) {
    setStatus(`The page could not start: ${error.message}`, true);
    return;
  }
  $("bicycle").addEventListener("change", onBicycleChange);
  $("reset").addEventListener("click", () => { setSlidersToOriginal(); requestAnalysis(); });
  $("max-speed").addEventListener("change", requestAnalysis);
  for (const id of ["check-speed", "check-unit"]) {
    $(id).addEventListener("input", () => { render(); requestAnalysis(); });
  }
  $("design-form").addEventListener("submit", design);
  window.addEventListener("resize", render);
  onBicycleChange();
}

start();
