//! The designer's web page and its JSON API, served by `bikedyn serve`.
//!
//! One page (HTML, script and style compiled into the program, no external resources) and
//! four JSON routes; speeds in m/s, lengths in m, angles in degrees (the simulation's in
//! rad), masses in kg:
//!
//! - `GET /api/bicycles`: the usable library bicycles and the adjustable geometry's inputs
//!   with their values and bounds.
//! - `POST /api/analyse` `{"bicycle": NAME}` or `{"geometry": {INPUT: VALUE, …}}` (inputs
//!   `trail`, `head_tube_angle_deg`, `front_wheel_diameter`, `wheelbase`, `rider_mass`,
//!   each optional, changing the nominal geometry), optional `"max_speed"` of the
//!   eigenvalue sweep (default 10, at most 20) and `"check_speed"` (m/s): the stability,
//!   `speed_check` (for `check_speed`: `self_stable`, `below_weave_by`, `above_capsize_by`,
//!   decided by [`crate::analysis::Stability::at`]; `null` without one), the eigenvalues at
//!   [`SWEEP_POINTS`] speeds from 0 and the data for a side view.
//! - `POST /api/design` `{"geometry": {…}, "weave_below": V1, "capsize_above": V2,
//!   "vary": [INPUT, …]}` (`capsize_above`, `vary` optional): the inverse design of
//!   [`crate::inverse_design`] from that geometry.
//! - `POST /api/simulate` `{"bicycle": NAME}` or `{"geometry": {…}}`, `"speed"` (m/s, 0 to
//!   20), optional `lean_rate` (the push, rad/s, default 0.5, at most 2 either way) and
//!   `duration` (s, default 10, at most 30): the nonlinear motion from upright after the
//!   push, an object of the time, the model's lean and steer columns (named as its
//!   coordinates: `t`, `lean`, `steer` for the Whipple model) and `summary`, sampled every
//!   0.02 s (angles in rad).
//!
//! Every error of a request is a 4xx response `{"error": MESSAGE}`: malformed JSON (400), a
//! body over [`BODY_LIMIT`] bytes (413), a body that is not `application/json` (415), an
//! unknown field, a value out of range or an unknown bicycle (422), an unknown route (404)
//! or method (405). A failure of the server itself is a 500 of the same form.

mod api;
mod benchmark_side_view;
mod error;
mod sliders;

use std::io;
use std::sync::{Arc, OnceLock};

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::header;
use axum::response::IntoResponse;
use axum::routing::get;
use tokio::net::TcpListener;

use crate::geometry::{self, Geometry};
use crate::models::{self, Model};
pub use api::SWEEP_POINTS;
use error::ApiError;
pub use sliders::RIDER_MASS_BOUNDS;
use sliders::Slider;

/// Largest request body accepted (bytes); the largest valid request is well under 1 KiB.
pub const BODY_LIMIT: usize = 16 * 1024;

const INDEX_HTML: &str = include_str!("../../web/index.html");
const APP_JS: &str = include_str!("../../web/app.js");
const STYLE_CSS: &str = include_str!("../../web/style.css");

/// What every request handler shares.
struct AppState {
    model: &'static Model,
    /// The adjustable bicycle: the nominal geometry that the page's sliders change.
    nominal: Geometry,
    /// The inputs that requests may change, with their ranges.
    sliders: Vec<Slider>,
}

/// The routes of the page and its API.
pub fn router() -> Result<Router, String> {
    let model = models::find(models::DEFAULT_MODEL).map_err(|error| error.to_string())?;
    let nominal = geometry::nominal();
    // The same for every server of the process: derived once (a few hundred analyses).
    static SLIDERS: OnceLock<Result<Vec<Slider>, String>> = OnceLock::new();
    let sliders = SLIDERS
        .get_or_init(|| {
            sliders::sliders(&nominal, |geometry| api::analysable(model, geometry))
                .map_err(|error| format!("the page's sliders: {error}"))
        })
        .clone()?;
    let state = Arc::new(AppState { model, nominal, sliders });
    Ok(Router::new()
        .route("/", get(|| asset("text/html; charset=utf-8", INDEX_HTML)))
        .route("/app.js", get(|| asset("text/javascript; charset=utf-8", APP_JS)))
        .route("/style.css", get(|| asset("text/css; charset=utf-8", STYLE_CSS)))
        .route("/api/bicycles", get(api::bicycles))
        .route("/api/analyse", axum::routing::post(api::analyse))
        .route("/api/design", axum::routing::post(api::design))
        .route("/api/simulate", axum::routing::post(api::simulate))
        .fallback(|| async { ApiError::not_found("no such page or API route") })
        .method_not_allowed_fallback(|| async { ApiError::method_not_allowed() })
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(state))
}

async fn asset(content_type: &'static str, body: &'static str) -> impl IntoResponse {
    ([(header::CONTENT_TYPE, content_type)], body)
}

/// Serves the page and the API on `listener` until the process ends.
pub async fn serve(listener: TcpListener) -> io::Result<()> {
    let router = router().map_err(io::Error::other)?;
    axum::serve(listener, router).await
}
