//! HTTP/1.1 on one connection: the request heads and bodies read under the deadlines of
//! [`super`], handed to the router, and the answers written back.
//!
//! This layer, not a general-purpose server, reads the requests so that every refusal
//! before the router (a malformed head, one too large, a body too large or in an unknown
//! coding, a head or body that does not arrive in time) is a JSON error like the router's,
//! and so that the head has a deadline counted from the accept, which a client cannot
//! extend by sending a byte at a time.

use std::io::Write as _;

use axum::Router;
use axum::body::Body;
use axum::http::header::{CONNECTION, CONTENT_LENGTH, EXPECT, TRANSFER_ENCODING};
use axum::http::{HeaderMap, HeaderName, HeaderValue, Method, Request, StatusCode, Uri, Version};
use axum::response::{IntoResponse, Response};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;
use tokio::time::{Instant, sleep_until, timeout};
use tower_service::Service;

use super::connections::{Phase, Slot, Stop};
use super::error::ApiError;
use super::{BODY_LIMIT, BODY_TIMEOUT, HEAD_LIMIT, HEAD_TIMEOUT, LINGER, MAX_CONNECTIONS, MAX_HEADERS, WRITE_TIMEOUT};

/// Serves the requests that arrive on `stream` until the client closes it, a deadline
/// passes, a request asks to close or the connection is asked to stop. Without a `slot`
/// (every place taken by a busy connection) the client is told so and the stream closed.
pub(super) async fn serve(stream: TcpStream, router: Router, slot: Option<Slot>) {
    // Answers are written whole; waiting to fill packets would only delay them.
    let _ = stream.set_nodelay(true);
    let mut connection = Connection { stream, buffer: Vec::new() };
    let Some(slot) = slot else {
        let busy = format!("the server holds its maximum of {MAX_CONNECTIONS} connections, all busy: try again");
        connection.refuse(ApiError::new(StatusCode::SERVICE_UNAVAILABLE, busy)).await;
        return;
    };
    let mut head_deadline = Instant::now() + HEAD_TIMEOUT;
    loop {
        match connection.exchange(&router, &slot, head_deadline).await {
            Ok(Next::KeepAlive) => head_deadline = Instant::now() + HEAD_TIMEOUT,
            Ok(Next::Close) => {
                slot.enter(Phase::Idle);
                connection.close().await;
                return;
            }
            // Nothing was answered, so nothing can be lost to a reset: dropped at once.
            Err(Failure::Quiet) => return,
            Err(Failure::Refuse(error)) => {
                slot.enter(Phase::Idle);
                connection.refuse(error).await;
                return;
            }
        }
    }
}

/// What follows an answered request.
enum Next {
    KeepAlive,
    Close,
}

/// Why a connection ends before its request is answered.
enum Failure {
    /// Nothing to answer: the client closed or failed, or the connection idled out.
    Quiet,
    /// The request is refused with this error, and the connection closed.
    Refuse(ApiError),
}

impl From<ApiError> for Failure {
    fn from(error: ApiError) -> Self {
        Failure::Refuse(error)
    }
}

/// What the connection waits for, for the message when it does not arrive.
#[derive(Clone, Copy)]
enum Awaited {
    Head,
    Body,
}

/// How the request body is delimited.
#[derive(Debug)]
enum Framing {
    Empty,
    Length(usize),
    Chunked,
}

struct Connection {
    stream: TcpStream,
    /// Bytes read and not yet consumed: the start of the next head or of the body.
    buffer: Vec<u8>,
}

impl Connection {
    /// Reads one request, has the router answer it and writes the answer.
    async fn exchange(&mut self, router: &Router, slot: &Slot, head_deadline: Instant) -> Result<Next, Failure> {
        let head = self.read_head(slot, head_deadline).await?;
        let framing = framing(&head.headers)?;
        let keep_alive = head.version == Version::HTTP_11
            && !head.headers.get_all(CONNECTION).iter().any(|value| has_token(value, "close"));
        let body = self.read_body(slot, &head.headers, framing).await?;
        slot.enter(Phase::Busy);
        let answers_head = head.method == Method::HEAD;
        let mut request = Request::new(Body::from(body));
        *request.method_mut() = head.method;
        *request.uri_mut() = head.uri;
        *request.version_mut() = head.version;
        *request.headers_mut() = head.headers;
        let response = match router.clone().call(request).await {
            Ok(response) => response,
            Err(never) => match never {},
        };
        // A shutdown asked for meanwhile lets this answer out, then closes.
        let close = !keep_alive || slot.stop_asked().is_some();
        self.write(response, close, answers_head).await?;
        slot.enter(Phase::Idle);
        Ok(if close { Next::Close } else { Next::KeepAlive })
    }

    /// Reads more bytes into the buffer before `deadline`, unless the connection is asked
    /// to stop first.
    async fn fill(&mut self, slot: &Slot, deadline: Instant, awaited: Awaited) -> Result<(), Failure> {
        let mut chunk = [0; 8192];
        tokio::select! {
            read = self.stream.read(&mut chunk) => match read {
                Ok(0) | Err(_) => Err(Failure::Quiet),
                Ok(count) => {
                    self.buffer.extend_from_slice(&chunk[..count]);
                    Ok(())
                }
            },
            () = sleep_until(deadline) => Err(self.unfinished(slot, awaited, None)),
            stop = slot.stopped() => Err(self.unfinished(slot, awaited, Some(stop))),
        }
    }

    /// The end of a request that did not arrive in time (`stop` is `None`) or was stopped:
    /// quiet when none of it had arrived, a JSON error otherwise.
    fn unfinished(&self, slot: &Slot, awaited: Awaited, stop: Option<Stop>) -> Failure {
        if slot.phase() == Phase::Idle {
            return Failure::Quiet;
        }
        let (what, seconds) = match awaited {
            Awaited::Head => ("request head", HEAD_TIMEOUT.as_secs()),
            Awaited::Body => ("request body", BODY_TIMEOUT.as_secs()),
        };
        Failure::Refuse(match stop {
            None => ApiError::new(StatusCode::REQUEST_TIMEOUT, format!("the {what} did not arrive within {seconds} s")),
            Some(Stop::Shed) => ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                format!(
                    "the server holds its maximum of {MAX_CONNECTIONS} connections and closed this one, \
                     still sending its {what}, for a new one"
                ),
            ),
            Some(Stop::Shutdown) => ApiError::new(StatusCode::SERVICE_UNAVAILABLE, "the server is shutting down"),
        })
    }

    async fn read_head(&mut self, slot: &Slot, deadline: Instant) -> Result<Head, Failure> {
        loop {
            slot.enter(if self.buffer.is_empty() { Phase::Idle } else { Phase::Head });
            if let Some((head, length)) = parse_head(&self.buffer)? {
                self.buffer.drain(..length);
                return Ok(head);
            }
            self.fill(slot, deadline, Awaited::Head).await?;
        }
    }

    async fn read_body(&mut self, slot: &Slot, headers: &HeaderMap, framing: Framing) -> Result<Vec<u8>, Failure> {
        if matches!(framing, Framing::Empty) {
            return Ok(Vec::new());
        }
        if let Some(expectation) = headers.get(EXPECT) {
            if !expectation.as_bytes().eq_ignore_ascii_case(b"100-continue") {
                let message =
                    format!("unknown expectation `{}`: only 100-continue is met", expectation.to_str().unwrap_or("?"));
                return Err(ApiError::new(StatusCode::EXPECTATION_FAILED, message).into());
            }
            self.send(b"HTTP/1.1 100 Continue\r\n\r\n").await?;
        }
        slot.enter(Phase::Body);
        let deadline = Instant::now() + BODY_TIMEOUT;
        match framing {
            Framing::Empty => Ok(Vec::new()),
            Framing::Length(length) => {
                while self.buffer.len() < length {
                    self.fill(slot, deadline, Awaited::Body).await?;
                }
                Ok(self.buffer.drain(..length).collect())
            }
            Framing::Chunked => self.read_chunks(slot, deadline).await,
        }
    }

    /// A chunked body: chunks of `SIZE[;extensions]\r\nDATA\r\n` up to a chunk of size 0,
    /// then trailer fields (ignored) up to an empty line.
    async fn read_chunks(&mut self, slot: &Slot, deadline: Instant) -> Result<Vec<u8>, Failure> {
        let mut body = Vec::new();
        loop {
            let (start, size) = loop {
                match httparse::parse_chunk_size(&self.buffer) {
                    Ok(httparse::Status::Complete(found)) => break found,
                    Ok(httparse::Status::Partial) if self.buffer.len() < HEAD_LIMIT => {
                        self.fill(slot, deadline, Awaited::Body).await?;
                    }
                    _ => return Err(bad_request("malformed chunk size line in the chunked body").into()),
                }
            };
            if size > (BODY_LIMIT - body.len()) as u64 {
                return Err(body_too_large().into());
            }
            let end = start + size as usize;
            if size == 0 {
                self.buffer.drain(..start);
                return self.skip_trailers(slot, deadline).await.map(|()| body);
            }
            while self.buffer.len() < end + 2 {
                self.fill(slot, deadline, Awaited::Body).await?;
            }
            if &self.buffer[end..end + 2] != b"\r\n" {
                return Err(bad_request("a chunk of the chunked body is longer than its size").into());
            }
            body.extend_from_slice(&self.buffer[start..end]);
            self.buffer.drain(..end + 2);
        }
    }

    async fn skip_trailers(&mut self, slot: &Slot, deadline: Instant) -> Result<(), Failure> {
        let mut skipped = 0;
        loop {
            match self.buffer.windows(2).position(|pair| pair == b"\r\n") {
                Some(0) => {
                    self.buffer.drain(..2);
                    return Ok(());
                }
                Some(line) => {
                    skipped += line + 2;
                    self.buffer.drain(..line + 2);
                }
                None => self.fill(slot, deadline, Awaited::Body).await?,
            }
            if skipped + self.buffer.len() > HEAD_LIMIT {
                return Err(ApiError::new(
                    StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
                    format!("the trailer fields of the chunked body exceed {HEAD_LIMIT} bytes"),
                )
                .into());
            }
        }
    }

    /// Writes `response`, announcing `close` when the connection closes after it; the body
    /// stays out when answering a HEAD request.
    async fn write(&mut self, response: Response, close: bool, answers_head: bool) -> Result<(), Failure> {
        let (parts, body) = response.into_parts();
        let body = axum::body::to_bytes(body, usize::MAX).await.map_err(|_| Failure::Quiet)?;
        let mut out = Vec::with_capacity(body.len() + 512);
        let reason = parts.status.canonical_reason().unwrap_or("");
        // Writing into a vector cannot fail.
        let _ = write!(out, "HTTP/1.1 {} {reason}\r\n", parts.status.as_str());
        for (name, value) in parts.headers.iter().filter(|(name, _)| *name != CONNECTION && *name != TRANSFER_ENCODING)
        {
            out.extend_from_slice(name.as_str().as_bytes());
            out.extend_from_slice(b": ");
            out.extend_from_slice(value.as_bytes());
            out.extend_from_slice(b"\r\n");
        }
        if !parts.headers.contains_key(CONTENT_LENGTH) {
            let _ = write!(out, "content-length: {}\r\n", body.len());
        }
        if close {
            out.extend_from_slice(b"connection: close\r\n");
        }
        out.extend_from_slice(b"\r\n");
        if !answers_head {
            out.extend_from_slice(&body);
        }
        self.send(&out).await
    }

    async fn send(&mut self, bytes: &[u8]) -> Result<(), Failure> {
        match timeout(WRITE_TIMEOUT, self.stream.write_all(bytes)).await {
            Ok(Ok(())) => Ok(()),
            _ => Err(Failure::Quiet),
        }
    }

    /// Answers with `error` and closes.
    async fn refuse(&mut self, error: ApiError) {
        if self.write(error.into_response(), true, false).await.is_ok() {
            self.close().await;
        }
    }

    /// Closes after the last answer: the sending side first, then whatever the client
    /// still sends is read and dropped for up to [`LINGER`], so that the close does not
    /// reset the connection (and discard the answer) while unread request bytes remain.
    async fn close(&mut self) {
        if self.stream.shutdown().await.is_err() {
            return;
        }
        let mut scratch = [0; 8192];
        let _ =
            timeout(LINGER, async { while matches!(self.stream.read(&mut scratch).await, Ok(count) if count > 0) {} })
                .await;
    }
}

/// The request line and header fields.
#[derive(Debug)]
struct Head {
    method: Method,
    uri: Uri,
    version: Version,
    headers: HeaderMap,
}

/// The head at the start of `buffer` and its length in bytes, `None` while incomplete.
fn parse_head(buffer: &[u8]) -> Result<Option<(Head, usize)>, ApiError> {
    let mut fields = [httparse::EMPTY_HEADER; MAX_HEADERS];
    let mut request = httparse::Request::new(&mut fields);
    let length = match request.parse(buffer) {
        Ok(httparse::Status::Complete(length)) if length <= HEAD_LIMIT => length,
        Ok(httparse::Status::Partial) if buffer.len() < HEAD_LIMIT => return Ok(None),
        Ok(_) if !buffer[..HEAD_LIMIT.min(buffer.len())].contains(&b'\n') => {
            return Err(ApiError::new(
                StatusCode::URI_TOO_LONG,
                format!("the request line is longer than the request head may be, {HEAD_LIMIT} bytes"),
            ));
        }
        Ok(_) => {
            return Err(ApiError::new(
                StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
                format!("the request head is larger than {HEAD_LIMIT} bytes"),
            ));
        }
        Err(httparse::Error::TooManyHeaders) => {
            return Err(ApiError::new(
                StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
                format!("the request has more than {MAX_HEADERS} header fields"),
            ));
        }
        Err(error) => return Err(bad_request(format!("malformed request head: {error}"))),
    };
    let method = Method::from_bytes(request.method.unwrap_or_default().as_bytes())
        .map_err(|_| bad_request("malformed request method"))?;
    let uri: Uri = request.path.unwrap_or_default().parse().map_err(|_| bad_request("malformed request target"))?;
    let version = if request.version == Some(0) { Version::HTTP_10 } else { Version::HTTP_11 };
    let mut headers = HeaderMap::with_capacity(request.headers.len());
    for field in request.headers.iter() {
        let name = HeaderName::from_bytes(field.name.as_bytes())
            .map_err(|_| bad_request(format!("malformed header field name `{}`", field.name)))?;
        let value = HeaderValue::from_bytes(field.value)
            .map_err(|_| bad_request(format!("malformed value of the header field `{name}`")))?;
        headers.append(name, value);
    }
    Ok(Some((Head { method, uri, version, headers }, length)))
}

/// How the body of a request with `headers` is delimited (RFC 9112 §6.3), refusing what
/// could be read two ways and bodies over [`BODY_LIMIT`].
fn framing(headers: &HeaderMap) -> Result<Framing, ApiError> {
    let lengths: Vec<&HeaderValue> = headers.get_all(CONTENT_LENGTH).iter().collect();
    let codings: Vec<&HeaderValue> = headers.get_all(TRANSFER_ENCODING).iter().collect();
    if !codings.is_empty() {
        if !lengths.is_empty() {
            return Err(bad_request("a request may not give both Content-Length and Transfer-Encoding"));
        }
        let only_chunked = codings.iter().all(|value| value.as_bytes().trim_ascii().eq_ignore_ascii_case(b"chunked"));
        if codings.len() > 1 || !only_chunked {
            return Err(ApiError::new(
                StatusCode::NOT_IMPLEMENTED,
                "unknown Transfer-Encoding: only `chunked` is understood",
            ));
        }
        return Ok(Framing::Chunked);
    }
    let mut declared = lengths.iter().flat_map(|value| value.as_bytes().split(|&byte| byte == b','));
    let Some(first) = declared.next() else { return Ok(Framing::Empty) };
    let parse = |text: &[u8]| {
        let text = text.trim_ascii();
        (!text.is_empty() && text.iter().all(u8::is_ascii_digit))
            .then(|| std::str::from_utf8(text).ok()?.parse::<u64>().ok())
            .flatten()
    };
    let length = parse(first)
        .filter(|&length| declared.all(|other| parse(other) == Some(length)))
        .ok_or_else(|| bad_request("Content-Length must be one whole number of bytes"))?;
    if length > BODY_LIMIT as u64 {
        return Err(body_too_large());
    }
    Ok(if length == 0 { Framing::Empty } else { Framing::Length(length as usize) })
}

/// Whether a comma-separated header `value` lists `token` (case-insensitively).
fn has_token(value: &HeaderValue, token: &str) -> bool {
    value.as_bytes().split(|&byte| byte == b',').any(|item| item.trim_ascii().eq_ignore_ascii_case(token.as_bytes()))
}

fn bad_request(message: impl Into<String>) -> ApiError {
    ApiError::new(StatusCode::BAD_REQUEST, message)
}

fn body_too_large() -> ApiError {
    ApiError::new(
        StatusCode::PAYLOAD_TOO_LARGE,
        format!("length limit exceeded: a request body may have at most {BODY_LIMIT} bytes"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn headers(fields: &[(&'static str, &'static str)]) -> HeaderMap {
        let mut map = HeaderMap::new();
        for (name, value) in fields {
            map.append(*name, HeaderValue::from_static(value));
        }
        map
    }

    #[test]
    fn a_head_is_parsed_once_complete() {
        assert!(parse_head(b"GET / HTTP/1.1\r\nHost: x\r\n").unwrap().is_none());
        let (head, length) = parse_head(b"POST /api/analyse?x=1 HTTP/1.0\r\nHost: x\r\n\r\n{}").unwrap().unwrap();
        assert_eq!(
            (head.method, head.uri.path(), head.version, length),
            (Method::POST, "/api/analyse", Version::HTTP_10, 43)
        );
        assert_eq!(parse_head(b"GARBAGE\r\n\r\n").unwrap_err().status(), StatusCode::BAD_REQUEST);
        let long_line = format!("GET /{} HTTP/1.1", "a".repeat(HEAD_LIMIT));
        assert_eq!(parse_head(long_line.as_bytes()).unwrap_err().status(), StatusCode::URI_TOO_LONG);
        let large = format!("GET / HTTP/1.1\r\nCookie: {}", "a".repeat(HEAD_LIMIT));
        assert_eq!(parse_head(large.as_bytes()).unwrap_err().status(), StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE);
        let many = format!("GET / HTTP/1.1\r\n{}\r\n", "A: b\r\n".repeat(MAX_HEADERS + 1));
        assert_eq!(parse_head(many.as_bytes()).unwrap_err().status(), StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE);
    }

    #[test]
    fn a_body_is_framed_one_way_or_refused() {
        let framed = |fields| framing(&headers(fields)).map_err(|error| error.status());
        assert!(matches!(framed(&[]), Ok(Framing::Empty)));
        assert!(matches!(framed(&[("content-length", "12")]), Ok(Framing::Length(12))));
        assert!(matches!(framed(&[("content-length", "12, 12"), ("content-length", "12")]), Ok(Framing::Length(12))));
        assert!(matches!(framed(&[("transfer-encoding", "Chunked")]), Ok(Framing::Chunked)));
        assert_eq!(framed(&[("content-length", "12, 13")]).err(), Some(StatusCode::BAD_REQUEST));
        assert_eq!(framed(&[("content-length", "-1")]).err(), Some(StatusCode::BAD_REQUEST));
        assert_eq!(framed(&[("content-length", "+12")]).err(), Some(StatusCode::BAD_REQUEST));
        assert_eq!(framed(&[("content-length", "1000000000000")]).err(), Some(StatusCode::PAYLOAD_TOO_LARGE));
        assert_eq!(framed(&[("content-length", "99999999999999999999999")]).err(), Some(StatusCode::BAD_REQUEST));
        let both = [("content-length", "2"), ("transfer-encoding", "chunked")];
        assert_eq!(framed(&both).err(), Some(StatusCode::BAD_REQUEST));
        assert_eq!(framed(&[("transfer-encoding", "gzip, chunked")]).err(), Some(StatusCode::NOT_IMPLEMENTED));
    }
}
