//! A client for the web tests: the server of `bikedyn serve` started in this process on a
//! free loopback port, and requests to it over TCP.

#![allow(dead_code)] // each test module uses its own subset

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::{OnceLock, mpsc};
use std::time::Duration;

use bikedyn::web;
use serde_json::Value;

/// The address of the server shared by the tests, started on first use.
pub fn server() -> SocketAddr {
    static SERVER: OnceLock<SocketAddr> = OnceLock::new();
    *SERVER.get_or_init(|| {
        let (sender, receiver) = mpsc::channel();
        std::thread::spawn(move || {
            let runtime = tokio::runtime::Runtime::new().expect("a tokio runtime");
            runtime.block_on(async {
                let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.expect("a free loopback port");
                sender.send(listener.local_addr().expect("a bound address")).expect("the test waits");
                web::serve(listener, std::future::pending()).await.expect("the server runs");
            });
        });
        receiver.recv().expect("the server starts")
    })
}

#[derive(Debug)]
pub struct Response {
    pub status: u16,
    pub content_type: String,
    pub body: Vec<u8>,
}

impl Response {
    pub fn json(&self) -> Value {
        assert!(self.content_type.starts_with("application/json"), "{self:?}");
        serde_json::from_slice(&self.body).unwrap_or_else(|e| panic!("not JSON ({e}): {self:?}"))
    }

    /// The message of a JSON error, checked to have the given status.
    #[track_caller]
    pub fn error(&self, status: u16) -> String {
        assert_eq!(self.status, status, "{}", String::from_utf8_lossy(&self.body));
        let body = self.json();
        assert_eq!(body.as_object().map(|object| object.len()), Some(1), "{body}");
        body["error"].as_str().unwrap_or_else(|| panic!("no error message: {body}")).to_string()
    }
}

/// Sends `head` (request line and headers, without the blank line) and `body` on a new
/// connection and reads the whole answer.
pub fn exchange(head: &str, body: &[u8]) -> Response {
    let mut stream = TcpStream::connect(server()).expect("the server accepts connections");
    stream.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    let mut request = format!("{head}\r\nHost: localhost\r\nConnection: close\r\n\r\n").into_bytes();
    request.extend_from_slice(body);
    stream.write_all(&request).expect("the request is sent");
    let mut answer = Vec::new();
    stream.read_to_end(&mut answer).expect("the server answers");
    parse_response(&answer)
}

pub fn parse_response(answer: &[u8]) -> Response {
    let split = answer.windows(4).position(|window| window == b"\r\n\r\n").expect("a complete head");
    let head = String::from_utf8_lossy(&answer[..split]).to_string();
    let mut lines = head.split("\r\n");
    let status = lines.next().and_then(|line| line.split(' ').nth(1)).and_then(|code| code.parse().ok()).unwrap();
    let header = |name: &str| {
        head.split("\r\n")
            .filter_map(|line| line.split_once(':'))
            .find(|(key, _)| key.eq_ignore_ascii_case(name))
            .map(|(_, value)| value.trim().to_string())
    };
    let length: usize = header("content-length").and_then(|length| length.parse().ok()).expect("a content length");
    let body = answer[split + 4..].to_vec();
    assert_eq!(body.len(), length, "{head}");
    Response { status, content_type: header("content-type").unwrap_or_default(), body }
}

pub fn get(path: &str) -> Response {
    exchange(&format!("GET {path} HTTP/1.1"), b"")
}

pub fn post_with_type(path: &str, content_type: &str, body: &[u8]) -> Response {
    exchange(&format!("POST {path} HTTP/1.1\r\nContent-Type: {content_type}\r\nContent-Length: {}", body.len()), body)
}

pub fn post(path: &str, body: &str) -> Response {
    post_with_type(path, "application/json", body.as_bytes())
}

pub fn post_json(path: &str, body: &Value) -> Value {
    let response = post(path, &body.to_string());
    assert_eq!(response.status, 200, "{body}: {}", String::from_utf8_lossy(&response.body));
    response.json()
}
