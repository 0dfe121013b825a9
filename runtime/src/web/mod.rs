//! The designer's web page and its JSON API, served by `bikedyn serve`.
//!
//! One page (HTML, script and style compiled into the program, no external resources) and
//! four JSON routes; speeds in m/s, lengths in m, angles in degrees (the simulation's in
//! rad), masses in kg:
//!
//! - `GET /api/bicycles`: the usable library bicycles and the adjustable geometry's inputs
//!   with their values and the sliders' ranges: each input's design bounds narrowed to
//!   where the bicycle can be analysed with the other inputs at their values.
//! - `POST /api/analyse` `{"bicycle": NAME}` or `{"geometry": {INPUT: VALUE, …}}` (inputs
//!   `trail`, `head_tube_angle_deg`, `front_wheel_diameter`, `wheelbase`, `rider_mass`,
//!   each optional, changing the nominal geometry, within the design bounds of
//!   [`crate::inverse_design::DesignInput::bounds`] and for the rider mass
//!   [`RIDER_MASS_BOUNDS`]), optional `"max_speed"` of the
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
//! Every error of a request is a 4xx response `{"error": MESSAGE}`: a malformed request
//! head or JSON (400), an unknown route (404) or method (405), a head or body that does not
//! arrive in time (408, see below), a body over [`BODY_LIMIT`] bytes (413), a request line
//! over [`HEAD_LIMIT`] bytes (414), a body that is not `application/json` (415), an
//! expectation other than 100-continue (417), an unknown field, a value out of range or
//! subnormal, a shape that cannot be built or an unknown bicycle (422), a head over
//! [`HEAD_LIMIT`] bytes or [`MAX_HEADERS`] fields (431), a transfer coding other than
//! chunked (501). A failure of the server itself is a 500 of the same form, a refusal for
//! want of room a 503.
//!
//! # Slow and idle clients
//!
//! A request head must arrive whole within [`HEAD_TIMEOUT`] of the accept, or of the
//! previous answer on a kept-alive connection (the keep-alive idle timeout): a deadline, not
//! an inactivity timeout, so a byte a second does not hold a connection. Its body must
//! arrive within [`BODY_TIMEOUT`] of the head, and an answer must be taken within
//! [`WRITE_TIMEOUT`]. A connection that misses a deadline with part of a request sent gets a
//! 408; an idle one is closed quietly. At most [`MAX_CONNECTIONS`] are open: a new one
//! beyond takes the place of the one idle longest (none of whose next request has arrived),
//! else of the one longest sending its head, then its body; one being answered is never
//! shed. [`serve`] ends on its shutdown signal: it stops accepting, closes idle connections,
//! lets requests being answered finish (for up to [`SHUTDOWN_GRACE`]) and returns.

mod api;
mod benchmark_side_view;
mod connections;
mod error;
mod http1;
mod sliders;

use std::io;
use std::pin::pin;
use std::sync::{Arc, OnceLock};
use std::time::Duration;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::header;
use axum::response::IntoResponse;
use axum::routing::get;
use tokio::net::TcpListener;
use tokio::task::JoinSet;

use connections::Connections;

use crate::geometry::{self, Geometry};
use crate::models::{self, Model};
pub use api::SWEEP_POINTS;
use error::ApiError;
pub use sliders::RIDER_MASS_BOUNDS;
use sliders::Slider;

/// Largest request body accepted (bytes); the largest valid request is well under 1 KiB.
pub const BODY_LIMIT: usize = 16 * 1024;

/// Largest request head accepted (bytes): request line and header fields.
pub const HEAD_LIMIT: usize = 16 * 1024;

/// Most header fields a request may have.
pub const MAX_HEADERS: usize = 64;

/// Time for a whole request head from the accept, or from the previous answer.
pub const HEAD_TIMEOUT: Duration = Duration::from_secs(5);

/// Time for a whole request body from the end of its head.
pub const BODY_TIMEOUT: Duration = Duration::from_secs(5);

/// Time for the client to take a whole answer.
pub const WRITE_TIMEOUT: Duration = Duration::from_secs(5);

/// Most connections open at once.
pub const MAX_CONNECTIONS: usize = 256;

/// How long a shut-down server waits for the requests being answered.
pub const SHUTDOWN_GRACE: Duration = Duration::from_secs(5);

/// How long a connection that closes after an answer still reads and drops what the client
/// sends, so that the answer is not lost to a reset.
const LINGER: Duration = Duration::from_secs(1);

/// Pause after an accept fails for want of resources (e.g. file descriptors).
const ACCEPT_BACKOFF: Duration = Duration::from_millis(100);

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
    /// The answer of `GET /api/bicycles`.
    listing: serde_json::Value,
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
    let listing = api::listing(&nominal, &sliders);
    let state = Arc::new(AppState { model, nominal, sliders, listing });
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

/// Serves the page and the API on `listener` until `shutdown` completes, then shuts down
/// gracefully (see the module documentation).
pub async fn serve(listener: TcpListener, shutdown: impl Future<Output = ()>) -> io::Result<()> {
    let router = router().map_err(io::Error::other)?;
    let connections = Connections::new(MAX_CONNECTIONS);
    let mut tasks = JoinSet::new();
    let mut shutdown = pin!(shutdown);
    loop {
        let accepted = tokio::select! {
            () = &mut shutdown => break,
            accepted = listener.accept() => accepted,
        };
        while tasks.try_join_next().is_some() {}
        match accepted {
            Ok((stream, _)) => {
                tasks.spawn(http1::serve(stream, router.clone(), connections.admit()));
            }
            // A client that gave up before its accept is no reason to pause.
            Err(error) if error.kind() == io::ErrorKind::ConnectionAborted => {}
            Err(_) => tokio::time::sleep(ACCEPT_BACKOFF).await,
        }
    }
    drop(listener);
    connections.shut_down();
    // Connections still open after the grace are cut when `tasks` is dropped.
    let _ = tokio::time::timeout(SHUTDOWN_GRACE, async { while tasks.join_next().await.is_some() {} }).await;
    Ok(())
}
