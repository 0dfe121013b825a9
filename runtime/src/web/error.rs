//! Errors of the API: a status (4xx for a bad request) with `{"error": MESSAGE}`.

use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::json;

use crate::geometry::GeometryError;

#[derive(Debug)]
pub(super) struct ApiError {
    status: StatusCode,
    message: String,
}

impl ApiError {
    /// An error answered with `status`.
    pub fn new(status: StatusCode, message: impl Into<String>) -> Self {
        ApiError { status, message: message.into() }
    }

    #[cfg(test)]
    pub fn status(&self) -> StatusCode {
        self.status
    }

    /// A request that is well-formed JSON but asks for something invalid.
    pub fn invalid(message: impl Into<String>) -> Self {
        ApiError { status: StatusCode::UNPROCESSABLE_ENTITY, message: message.into() }
    }

    pub fn not_found(message: impl Into<String>) -> Self {
        ApiError { status: StatusCode::NOT_FOUND, message: message.into() }
    }

    /// A failure of the server itself (500), not of the request.
    pub fn internal(message: impl Into<String>) -> Self {
        ApiError { status: StatusCode::INTERNAL_SERVER_ERROR, message: message.into() }
    }

    pub fn method_not_allowed() -> Self {
        ApiError {
            status: StatusCode::METHOD_NOT_ALLOWED,
            message: "method not allowed: pages and /api/bicycles take GET, /api/analyse and /api/design POST"
                .to_string(),
        }
    }
}

/// Malformed JSON (400), a body too large (413), a wrong content type (415) or JSON of the
/// wrong shape (422), with axum's description of what is wrong.
impl From<JsonRejection> for ApiError {
    fn from(rejection: JsonRejection) -> Self {
        ApiError { status: rejection.status(), message: rejection.body_text() }
    }
}

/// What is wrong with a changed geometry (422), without the geometry's description that
/// starts the error's message: the request itself lists the changes.
impl From<GeometryError> for ApiError {
    fn from(error: GeometryError) -> Self {
        ApiError::invalid(error.kind().to_string())
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (self.status, Json(json!({ "error": self.message }))).into_response()
    }
}
