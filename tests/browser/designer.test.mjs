// Drives the page of `bikedyn serve` in headless Chromium: loads it, moves the trail slider
// with the mouse and checks that the stable range shown is the one `bikedyn stability`
// computes for the same geometry; checks the speed check and the push simulated at that
// speed (against `bikedyn simulate`), the "design it for me" form, a
// shape that cannot be built and a measured bicycle the same way; saves screenshots.
//
// Environment: BIKEDYN (the program; default target/release/bikedyn), CHROMIUM (default
// /usr/bin/chromium), SCREENSHOT (default target/browser/screenshot.png).
import { spawn, execFileSync } from "node:child_process";
import { mkdtempSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { createInterface } from "node:readline";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "../..");
const program = process.env.BIKEDYN ?? join(root, "target/release/bikedyn");
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const screenshot = process.env.SCREENSHOT ?? join(root, "target/browser/screenshot.png");
const nominalFile = join(root, "runtime/data/nominal-bicycle.toml");
const KMH_PER_MPS = 3.6;

const failures = [];
function check(condition, message) {
  if (!condition) failures.push(message);
  console.log(`${condition ? "ok  " : "FAIL"} ${message}`);
}

/// `bikedyn ARGS --json`, parsed.
function cli(...args) {
  return JSON.parse(execFileSync(program, [...args, "--json"], { encoding: "utf8" }));
}

/// A geometry file: the nominal one with `trail` (m) changed.
function geometryFile(directory, trail) {
  const text = readFileSync(nominalFile, "utf8");
  const changed = text.replace(/^trail = 0\.0602 /m, `trail = ${trail} `);
  if (changed === text) throw new Error(`no trail line to change in ${nominalFile}`);
  const path = join(directory, `trail-${trail}.toml`);
  writeFileSync(path, changed);
  return path;
}

/// Starts `bikedyn serve` on a free port; resolves to the server process and its address.
function startServer() {
  const server = spawn(program, ["serve", "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
  return new Promise((resolveStart, rejectStart) => {
    server.on("error", rejectStart);
    server.on("exit", (code) => rejectStart(new Error(`bikedyn serve exited with ${code}`)));
    createInterface({ input: server.stdout }).once("line", (line) => {
      const url = line.match(/http:\/\/[^/\s]+\//);
      if (url) resolveStart({ server, url: url[0] });
      else rejectStart(new Error(`unexpected first line from bikedyn serve: ${line}`));
    });
  });
}

const relativeDifference = (a, b) => Math.abs(a - b) / Math.abs(b);
const kmh = (mps) => (mps * KMH_PER_MPS).toFixed(1);

/// What the page's headline shows: the speeds it holds (m/s) and the km/h it prints.
async function headline(page) {
  return page.$eval("#range-text", (element) => ({
    weave: Number(element.dataset.weaveSpeed),
    capsize: Number(element.dataset.capsizeSpeed),
    weaveText: element.querySelector("#weave-kmh")?.textContent,
    capsizeText: element.querySelector("#capsize-kmh")?.textContent,
  }));
}

/// Waits until the plot shows the answer for the sliders' current values.
async function waitForSliders(page) {
  await page.waitForFunction(() => {
    const request = document.getElementById("plot").dataset.request;
    // geometryChanges() is the page's own reading of its sliders.
    return request !== undefined && JSON.stringify(JSON.parse(request).geometry) === JSON.stringify(geometryChanges());
  });
}

/// Waits until the plot shows the answer for the library bicycle `name`.
async function waitForBicycle(page, name) {
  await page.waitForFunction((name) => {
    const request = document.getElementById("plot").dataset.request;
    return request !== undefined && JSON.parse(request).bicycle === name;
  }, name);
}

/// The value of a slider as the page sends it (SI units), rounded as the page rounds it.
async function sliderValue(page, name, factor) {
  const shown = Number(await page.locator(`#slider-${name}`).inputValue());
  return Number((shown / factor).toPrecision(12));
}

/// Checks that the page's headline is `expected` (a `bikedyn stability --json` answer).
async function checkHeadline(page, expected, what) {
  const shown = await headline(page);
  check(relativeDifference(shown.weave, expected.weave_speed) < 1e-12,
    `${what}: weave speed ${shown.weave} m/s is the CLI's ${expected.weave_speed} m/s`);
  check(relativeDifference(shown.capsize, expected.capsize_speed) < 1e-12,
    `${what}: capsize speed ${shown.capsize} m/s is the CLI's ${expected.capsize_speed} m/s`);
  check(shown.weaveText === kmh(expected.weave_speed) && shown.capsizeText === kmh(expected.capsize_speed),
    `${what}: the headline says ${shown.weaveText} to ${shown.capsizeText} km/h`);
  return shown;
}

async function main() {
  const scratch = mkdtempSync(join(tmpdir(), "bikedyn-browser-"));
  const { server, url } = await startServer();
  const context = await chromium.launchPersistentContext(join(scratch, "profile"), {
    executablePath: browserPath,
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking"],
    viewport: { width: 1280, height: 1000 },
  });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on("pageerror", (error) => check(false, `no script error on the page (${error.message})`));
    // The browser logs every 4xx answer as an error; only the one the test provokes is expected.
    let rejectionExpected = false;
    page.on("console", (message) => {
      const expected = rejectionExpected && message.text().includes("status of 422");
      if (message.type() === "error" && !expected) check(false, `no console error (${message.text()})`);
    });
    await page.goto(url);

    // The page opens on the adjustable bicycle as it is: the nominal geometry.
    await waitForSliders(page);
    const before = await checkHeadline(page, cli("stability", "--geometry", nominalFile), "nominal geometry");

    // Drag the trail slider three quarters of the way along its track.
    const slider = page.locator("#slider-trail");
    const box = await slider.boundingBox();
    const thumbX = box.x + (box.width * 60.2) / 150;
    await page.mouse.move(thumbX, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.75, box.y + box.height / 2, { steps: 8 });
    await page.mouse.up();
    const trail = await sliderValue(page, "trail", 1000);
    check(trail > 0.1 && trail < 0.125, `the slider moved the trail to ${trail} m`);
    await waitForSliders(page);
    const moved = await checkHeadline(page, cli("stability", "--geometry", geometryFile(scratch, trail)), `trail ${trail} m`);
    check(moved.weave > before.weave && moved.capsize > before.capsize,
      "a longer trail raises the weave and capsize speeds");
    const updateMs = Number(await page.$eval("#plot", (plot) => plot.dataset.updateMs));
    // A measurement, not a check: how fast the page follows belongs to BENCHMARKS.md.
    check(Number.isFinite(updateMs) && updateMs > 0, `the page timed its answer to the slider: ${updateMs} ms`);

    // The speed check agrees with `bikedyn stability --check-speed`.
    for (const speed of ["10", "17"]) {
      await page.fill("#check-speed", speed);
      await page.selectOption("#check-unit", "km/h");
      const expected = cli("stability", "--geometry", geometryFile(scratch, trail), "--check-speed", `${speed}km/h`);
      // The server's answer for this speed.
      await page.waitForFunction(
        (mps) => Math.abs(Number(document.getElementById("check-answer").dataset.speed) - mps) < 1e-9,
        Number(speed) / KMH_PER_MPS,
      );
      const shown = await page.$eval("#check-answer", (answer) => answer.dataset.selfStable);
      check(shown === String(expected.self_stable), `at ${speed} km/h the page says self-stable = ${shown}, as the CLI`);

      // The rider effort panel shows the least lean-rate gain of `bikedyn control`.
      const control = cli("control", "--geometry", geometryFile(scratch, trail), "--speed", `${speed}km/h`,
        "--gain-on", "steer_torque/lean_rate");
      const least = await page.$eval("#rider-effort", (panel) => panel.dataset.leastGain);
      const agrees = control.least_gain === null ? least === "none"
        : Math.abs(Number(least) - control.least_gain) <= 1e-9 * Math.max(1, Math.abs(control.least_gain));
      check(agrees,
        `at ${speed} km/h the rider effort panel shows K = ${least}, as \`bikedyn control\` (${control.least_gain})`);

      // The push at that speed: the page's simulation falls or not as `bikedyn simulate`'s.
      const mps = Number(speed) / KMH_PER_MPS;
      await page.waitForFunction((mps) => {
        const request = document.getElementById("push-plot").dataset.request;
        return request !== undefined && Math.abs(JSON.parse(request).speed - mps) < 1e-12;
      }, mps);
      const simulated = cli("simulate", "--geometry", geometryFile(scratch, trail), "--speed", String(mps),
        "--lean-rate", "0.5", "--duration", "10", "--step", "0.02").summary;
      const push = await page.$eval("#push-answer", (answer) => ({ fell: answer.dataset.fellOver, text: answer.textContent }));
      check(push.fell === String(simulated.fell_over),
        `after a push at ${speed} km/h the page says fell over = ${push.fell}, as the CLI: "${push.text}"`);
    }

    // "Design it for me" finds what `bikedyn design` finds from the same geometry.
    await page.fill("#weave-below", "14");
    await page.click("#design-button");
    await page.waitForSelector("#design-result button");
    const designed = cli("design", "--geometry", geometryFile(scratch, trail), "--weave-below", "14km/h").outcome;
    check(designed.result === "met", `bikedyn design meets a weave speed of 14 km/h (${designed.result})`);
    await page.click("#design-result button");
    const appliedTrail = await sliderValue(page, "trail", 1000);
    await waitForSliders(page);
    const designedTrail = designed.inputs.find((input) => input.input === "trail").designed;
    check(Math.abs(appliedTrail - designedTrail) <= 0.00005,
      `the applied trail ${appliedTrail} m is the designed ${designedTrail} m to the slider's 0.1 mm`);
    const afterDesign = await headline(page);
    check(afterDesign.weave * KMH_PER_MPS < 14.05,
      `with the applied design it balances itself from ${kmh(afterDesign.weave)} km/h`);
    mkdirSync(dirname(screenshot), { recursive: true });
    await page.screenshot({ path: screenshot, fullPage: true });

    // A shape that cannot be built: every slider's whole range can be analysed with the
    // others nominal, but with the designed, longer trail the rider's arms do not reach the
    // bars of the longest frame. The page says so and greys out the previous answers.
    rejectionExpected = true;
    await page.focus("#slider-wheelbase");
    await page.keyboard.press("End");
    await page.waitForFunction(() => document.getElementById("status").textContent.includes("cannot be analysed"));
    rejectionExpected = false;
    const status = await page.textContent("#status");
    check(status.includes("the arms cannot reach the handlebar"), `the page explains: ${status}`);
    check(await page.$eval("#range-text", (text) => text.classList.contains("stale")), "the old answer is greyed out");
    await page.click("#reset");
    await waitForSliders(page);
    check(!(await page.$eval("#range-text", (text) => text.classList.contains("stale"))), "reset gives an answer again");
    await checkHeadline(page, cli("stability", "--geometry", nominalFile), "after reset");

    // A measured bicycle with its rider.
    await page.selectOption("#bicycle", "Browser+Jason");
    await waitForBicycle(page, "Browser+Jason");
    await checkHeadline(page, cli("stability", "--bicycle", "Browser+Jason"), "Browser+Jason");
    check(await slider.isDisabled(), "a measured bicycle's sliders are disabled");
    // Its measured parameters carry uncertainties: the headline gives the band, as the CLI.
    const uncertain = cli("stability", "--bicycle", "Browser+Jason", "--uncertainty");
    const bands = await page.$$eval("#range-text .band", (spans) => spans.map((span) => span.textContent));
    const expectedBands = [uncertain.uncertainty.weave_speed_std, uncertain.uncertainty.capsize_speed_std]
      .map((std) => ` ± ${kmh(std)}`);
    check(JSON.stringify(bands) === JSON.stringify(expectedBands),
      `Browser+Jason: the headline's bands ${JSON.stringify(bands)} are the CLI's ${JSON.stringify(expectedBands)}`);
    await page.screenshot({ path: screenshot.replace(/\.png$/, "-measured.png"), fullPage: true });
  } finally {
    await context.close();
    server.kill();
    rmSync(scratch, { recursive: true, force: true });
  }
}

try {
  await main();
} catch (error) {
  failures.push(error.stack ?? String(error));
  console.log(`FAIL ${error.stack ?? error}`);
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log(`all checks passed; screenshot: ${screenshot}`);
