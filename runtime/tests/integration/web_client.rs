//! A client for the web tests: servers of `bikedyn serve` started in this process on free
//! loopback ports, and requests to them over TCP.

#![allow(dead_code)] // each test module uses its own subset

use std::io::{ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::{OnceLock, mpsc};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use bikedyn::web;
use serde_json::Value;

/// The address of the server shared by the tests, started on first use.
pub fn server() -> SocketAddr {
    static SERVER: OnceLock<SocketAddr> = OnceLock::new();
    *SERVER.get_or_init(|| start_server().address)
}

/// A server of its own, for a test that fills it with connections or shuts it down.
pub struct Server {
    pub address: SocketAddr,
    shutdown: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl Server {
    /// Sends the shutdown signal and waits until `serve` has returned.
    pub fn shut_down(mut self) {
        self.shutdown.take().expect("not yet shut down").send(()).expect("the server listens");
        self.thread.take().expect("a server thread").join().expect("the server returns");
    }
}

/// Starts a server on its own thread and runtime and waits until it answers; it runs until
/// [`Server::shut_down`], or until the test binary ends.
pub fn start_server() -> Server {
    let (sender, receiver) = mpsc::channel();
    let (shutdown, signal) = tokio::sync::oneshot::channel::<()>();
    let thread = std::thread::spawn(move || {
        let runtime = tokio::runtime::Runtime::new().expect("a tokio runtime");
        runtime.block_on(async {
            let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.expect("a free loopback port");
            sender.send(listener.local_addr().expect("a bound address")).expect("the test waits");
            let signal = async {
                // A dropped sender (a test that never shuts its server down) is no signal.
                if signal.await.is_err() {
                    std::future::pending::<()>().await;
                }
            };
            web::serve(listener, signal).await.expect("the server runs");
        });
    });
    let address = receiver.recv().expect("the server starts");
    // Answered once the router is made (the sliders' ranges take a moment): from then on
    // the tests' clocks run with the server's.
    assert_eq!(exchange_with(address, "GET /style.css HTTP/1.1", b"").status, 200);
    Server { address, shutdown: Some(shutdown), thread: Some(thread) }
}

#[derive(Debug)]
pub struct Response {
    pub status: u16,
    pub content_type: String,
    pub body: Vec<u8>,
    /// Whether the server announced that it closes the connection.
    pub closes: bool,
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

/// Connects to `address`, reads time out after a minute.
pub fn connect(address: SocketAddr) -> TcpStream {
    let stream = TcpStream::connect(address).expect("the server accepts connections");
    stream.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    stream
}

/// Sends `head` (request line and headers, without the blank line) and `body` on a new
/// connection to the shared server and reads the whole answer.
pub fn exchange(head: &str, body: &[u8]) -> Response {
    exchange_with(server(), head, body)
}

/// The same with the server at `address`.
pub fn exchange_with(address: SocketAddr, head: &str, body: &[u8]) -> Response {
    let mut request = format!("{head}\r\nHost: localhost\r\nConnection: close\r\n\r\n").into_bytes();
    request.extend_from_slice(body);
    send_raw(address, &request)
}

/// Sends `bytes` as they are on a new connection and reads the answer up to the close.
pub fn send_raw(address: SocketAddr, bytes: &[u8]) -> Response {
    let mut stream = connect(address);
    stream.write_all(bytes).expect("the request is sent");
    let mut answer = Vec::new();
    stream.read_to_end(&mut answer).expect("the server answers");
    parse_response(&answer)
}

pub fn parse_response(answer: &[u8]) -> Response {
    let split = answer.windows(4).position(|window| window == b"\r\n\r\n").expect("a complete head");
    let (mut response, length) = parse_head(&answer[..split]);
    response.body = answer[split + 4..].to_vec();
    assert_eq!(response.body.len(), length, "{}", String::from_utf8_lossy(&answer[..split]));
    response
}

/// The status and headers of a response head (without its blank line), and its length.
fn parse_head(head: &[u8]) -> (Response, usize) {
    let head = String::from_utf8_lossy(head).to_string();
    let status = head.split(' ').nth(1).and_then(|code| code.parse().ok()).expect("a status");
    let header = |name: &str| {
        head.split("\r\n")
            .skip(1)
            .filter_map(|line| line.split_once(':'))
            .find(|(key, _)| key.eq_ignore_ascii_case(name))
            .map(|(_, value)| value.trim().to_string())
    };
    let length: usize = header("content-length").and_then(|length| length.parse().ok()).expect("a content length");
    let closes = header("connection").is_some_and(|value| value.eq_ignore_ascii_case("close"));
    (Response { status, content_type: header("content-type").unwrap_or_default(), body: Vec::new(), closes }, length)
}

/// Reads one response from a kept-alive connection: its head, then as many body bytes as it
/// announces.
pub fn read_response(stream: &mut TcpStream) -> Response {
    let mut received = Vec::new();
    let mut byte = [0; 1];
    while !received.ends_with(b"\r\n\r\n") {
        stream.read_exact(&mut byte).expect("a response head");
        received.push(byte[0]);
    }
    let (mut response, length) = parse_head(&received[..received.len() - 4]);
    response.body = vec![0; length];
    stream.read_exact(&mut response.body).expect("the announced body");
    response
}

/// Waits up to `patience` for the server to close `stream`, adding what it still sends to
/// `received`; whether it closed.
pub fn closed_within(stream: &mut TcpStream, patience: Duration, received: &mut Vec<u8>) -> bool {
    let end = Instant::now() + patience;
    let mut chunk = [0; 4096];
    loop {
        let left = end.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return false;
        }
        stream.set_read_timeout(Some(left)).unwrap();
        match stream.read(&mut chunk) {
            Ok(0) => return true,
            Ok(count) => received.extend_from_slice(&chunk[..count]),
            Err(error) if matches!(error.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => return false,
            Err(error) if error.kind() == ErrorKind::Interrupted => {}
            // A reset is a close too.
            Err(_) => return true,
        }
    }
}

/// What the server sent on `stream` before closing it, if it has closed it by now.
pub fn closed_now(stream: &mut TcpStream) -> Option<Vec<u8>> {
    stream.set_nonblocking(true).unwrap();
    let mut received = Vec::new();
    let mut chunk = [0; 4096];
    let closed = loop {
        match stream.read(&mut chunk) {
            Ok(0) => break true,
            Ok(count) => received.extend_from_slice(&chunk[..count]),
            Err(error) if error.kind() == ErrorKind::WouldBlock => break false,
            Err(error) if error.kind() == ErrorKind::Interrupted => {}
            Err(_) => break true,
        }
    };
    stream.set_nonblocking(false).unwrap();
    closed.then_some(received)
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
