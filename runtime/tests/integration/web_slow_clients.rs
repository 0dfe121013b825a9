//! The server before its router: refusals of malformed and oversized requests as JSON,
//! keep-alive, and the deadlines and connection cap that shed slow and idle clients while
//! others are served.

use std::io::Write;
use std::net::{SocketAddr, TcpStream};
use std::thread;
use std::time::{Duration, Instant};

use bikedyn::web;

use crate::web_client::{
    closed_now, closed_within, connect, exchange_with, parse_response, read_response, send_raw, server, start_server,
};

#[track_caller]
fn refusal(bytes: &[u8], status: u16, part: &str) {
    let message = send_raw(server(), bytes).error(status);
    assert!(message.contains(part), "`{part}` missing from: {message}");
}

#[test]
fn refusals_before_the_router_are_json() {
    refusal(b"GARBAGE\r\n\r\n", 400, "malformed request head");
    refusal(b"GET / HTTP/1.1\r\nBad Name: x\r\n\r\n", 400, "malformed request head");
    refusal(b"GET / HTTP/2.0\r\n\r\n", 400, "malformed request head");
    let long_line = format!("GET /{} HTTP/1.1\r\n\r\n", "a".repeat(web::HEAD_LIMIT));
    refusal(long_line.as_bytes(), 414, "request line is longer");
    let large = format!("GET / HTTP/1.1\r\nCookie: {}\r\n\r\n", "a".repeat(web::HEAD_LIMIT));
    refusal(large.as_bytes(), 431, "request head is larger than 16384 bytes");
    let many = format!("GET / HTTP/1.1\r\n{}\r\n", "A: b\r\n".repeat(web::MAX_HEADERS + 1));
    refusal(many.as_bytes(), 431, "more than 64 header fields");
    let both = "POST /api/analyse HTTP/1.1\r\nContent-Length: 2\r\nTransfer-Encoding: chunked\r\n\r\n{}";
    refusal(both.as_bytes(), 400, "both Content-Length and Transfer-Encoding");
    refusal(b"POST /api/analyse HTTP/1.1\r\nTransfer-Encoding: gzip\r\n\r\n", 501, "only `chunked`");
    refusal(b"POST /api/analyse HTTP/1.1\r\nContent-Length: x\r\n\r\n", 400, "Content-Length must be");
    refusal(b"POST /api/analyse HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n", 400, "malformed chunk size");
    refusal(b"POST /api/analyse HTTP/1.1\r\nContent-Length: 2\r\nExpect: magic\r\n\r\n{}", 417, "magic");

    // A request announcing a terabyte is refused at once, before any of the body.
    let started = Instant::now();
    let terabyte =
        "POST /api/analyse HTTP/1.1\r\nContent-Type: application/json\r\nContent-Length: 1000000000000\r\n\r\n{";
    refusal(terabyte.as_bytes(), 413, "length limit exceeded");
    assert!(started.elapsed() < Duration::from_secs(2), "{:?}", started.elapsed());
}

#[test]
fn requests_share_a_kept_alive_connection_and_may_expect_to_continue() {
    let mut stream = connect(server());
    // Two requests in one write (pipelined), then a third.
    stream.write_all(b"GET /api/bicycles HTTP/1.1\r\nHost: x\r\n\r\nHEAD / HTTP/1.1\r\nHost: x\r\n\r\n").expect("sent");
    let bicycles = read_response(&mut stream);
    assert_eq!((bicycles.status, bicycles.closes), (200, false));
    assert!(bicycles.json()["bicycles"].is_array());
    // A HEAD answer announces the page's length and sends no body: the next answer follows.
    let mut head = [0; 1];
    let mut text = Vec::new();
    while !text.ends_with(b"\r\n\r\n") {
        std::io::Read::read_exact(&mut stream, &mut head).expect("a head");
        text.push(head[0]);
    }
    let text = String::from_utf8_lossy(&text).to_lowercase();
    assert!(text.starts_with("http/1.1 200") && text.contains("content-length: "), "{text}");

    let body = br#"{"bicycle": "Benchmark", "max_speed": 8}"#;
    let head = format!(
        "POST /api/analyse HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\nExpect: 100-continue\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes()).expect("sent");
    let mut continue_line = [0; 25];
    std::io::Read::read_exact(&mut stream, &mut continue_line).expect("100 Continue");
    assert_eq!(&continue_line, b"HTTP/1.1 100 Continue\r\n\r\n");
    stream.write_all(body).expect("sent");
    let analysis = read_response(&mut stream);
    assert_eq!(analysis.status, 200);
    assert_eq!(analysis.json()["speeds"][200], 8.0);

    // Chunked, with an extension and a trailer.
    let chunked = "POST /api/analyse HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n\
                   5;note=x\r\n{\"bic\r\n13\r\nycle\": \"Benchmark\"}\r\n0\r\nTrailer: y\r\n\r\n";
    stream.write_all(chunked.as_bytes()).expect("sent");
    let last = read_response(&mut stream);
    assert_eq!((last.status, last.closes), (200, true));
    let mut rest = Vec::new();
    assert!(closed_within(&mut stream, Duration::from_secs(3), &mut rest) && rest.is_empty());
}

/// What a hostile client saw: when the server closed its connection (from when the client
/// started) and what it answered.
struct Closed {
    after: Duration,
    answer: Vec<u8>,
}

/// Runs `client` on its own thread: it connects to `address` and does its part, watching
/// for the close as it goes (through [`Watch`]), then waits for the close.
fn hostile(address: SocketAddr, client: impl FnOnce(&mut Watch) + Send + 'static) -> thread::JoinHandle<Closed> {
    thread::spawn(move || {
        let started = Instant::now();
        let mut watch = Watch { stream: connect(address), answer: Vec::new(), closed: None, started };
        client(&mut watch);
        if watch.closed.is_none() {
            assert!(watch.pause(Duration::from_secs(15)), "the server closes the connection");
        }
        Closed { after: watch.closed.expect("closed"), answer: watch.answer }
    })
}

/// A hostile client's connection and what it has seen of the server.
struct Watch {
    stream: TcpStream,
    answer: Vec<u8>,
    /// When the server closed the connection, from the start.
    closed: Option<Duration>,
    started: Instant,
}

impl Watch {
    /// Waits for `time` or the close, whichever comes first; whether the connection closed.
    fn pause(&mut self, time: Duration) -> bool {
        if closed_within(&mut self.stream, time, &mut self.answer) {
            self.closed = Some(self.started.elapsed());
        }
        self.closed.is_some()
    }

    fn send(&mut self, bytes: &[u8]) {
        self.stream.write_all(bytes).expect("sent");
    }
}

/// Sends `text` piece by piece, a piece a second, until the server closes the connection.
fn dribble(watch: &mut Watch, pieces: impl Iterator<Item = Vec<u8>>) {
    for piece in pieces {
        if watch.stream.write_all(&piece).is_err() || watch.pause(Duration::from_secs(1)) {
            return;
        }
    }
}

#[test]
fn slow_and_idle_clients_are_closed_within_their_timeouts_while_others_are_served() {
    let server = start_server();
    let address = server.address;
    let head_line = "GET /api/bicycles HTTP/1.1\r\nHost: x\r\nX-Slow: a header that never ends\r\n\r\n";
    let slow: Vec<_> =
        (0..5).map(|_| hostile(address, |watch| dribble(watch, head_line.bytes().map(|byte| vec![byte])))).collect();
    // Or a whole header line a second.
    let line_a_second = hostile(address, |watch| {
        let lines = std::iter::once(b"GET / HTTP/1.1\r\n".to_vec()).chain(std::iter::repeat(b"X-Line: x\r\n".to_vec()));
        dribble(watch, lines.take(20));
    });
    let idle: Vec<_> = (0..64).map(|_| hostile(address, |_| {})).collect();
    let kept_alive = hostile(address, |watch| {
        watch.send(b"GET /style.css HTTP/1.1\r\nHost: x\r\n\r\n");
        assert_eq!(read_response(&mut watch.stream).status, 200);
        watch.started = Instant::now();
    });
    let missing_body = hostile(address, |watch| {
        watch.send(b"POST /api/analyse HTTP/1.1\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{");
    });
    // It keeps sending, as a client with a terabyte would.
    let huge_body = hostile(address, |watch| {
        let head = b"POST /api/analyse HTTP/1.1\r\nContent-Length: 1000000000000\r\n\r\n".to_vec();
        dribble(watch, std::iter::once(head).chain(std::iter::repeat(vec![b' '; 1024])).take(20));
    });

    // Meanwhile others are served promptly.
    for _ in 0..4 {
        thread::sleep(Duration::from_millis(1200));
        let started = Instant::now();
        let response = exchange_with(address, "GET /api/bicycles HTTP/1.1", b"");
        assert_eq!(response.status, 200);
        assert!(started.elapsed() < Duration::from_secs(2), "served in {:?}", started.elapsed());
    }

    let head = web::HEAD_TIMEOUT;
    let within = |closed: &Closed, timeout: Duration, what: &str| {
        // The deadline, plus scheduling slack; never before it.
        assert!(closed.after >= timeout - Duration::from_millis(100), "{what}: closed after {:?}", closed.after);
        assert!(closed.after <= timeout + Duration::from_millis(1500), "{what}: closed after {:?}", closed.after);
    };
    for client in slow.into_iter().chain([line_a_second]) {
        let closed = client.join().unwrap();
        within(&closed, head, "a head sent a byte or a line a second");
        let message = parse_response(&closed.answer).error(408);
        assert_eq!(message, "the request head did not arrive within 5 s");
    }
    for client in idle {
        let closed = client.join().unwrap();
        within(&closed, head, "an idle connection");
        assert!(closed.answer.is_empty(), "an idle connection is closed without a word");
    }
    let closed = kept_alive.join().unwrap();
    within(&closed, head, "a kept-alive connection");
    assert!(closed.answer.is_empty());
    let closed = missing_body.join().unwrap();
    within(&closed, web::BODY_TIMEOUT, "a body that never arrives");
    assert_eq!(parse_response(&closed.answer).error(408), "the request body did not arrive within 5 s");
    let closed = huge_body.join().unwrap();
    assert!(closed.after < Duration::from_secs(2), "a terabyte body: closed after {:?}", closed.after);
    assert!(parse_response(&closed.answer).error(413).contains("length limit exceeded"));
    server.shut_down();
}

#[test]
fn at_the_cap_the_idlest_connections_make_room_for_new_requests() {
    let server = start_server();
    let address = server.address;
    let idle: Vec<TcpStream> = (0..web::MAX_CONNECTIONS).map(|_| connect(address)).collect();
    thread::sleep(Duration::from_millis(300));
    let response = exchange_with(address, "GET /api/bicycles HTTP/1.1", b"");
    assert_eq!(response.status, 200, "served at the cap");
    thread::sleep(Duration::from_millis(200));
    let mut shed = 0;
    for mut stream in idle {
        if let Some(answer) = closed_now(&mut stream) {
            assert!(answer.is_empty(), "an idle connection is shed without a word");
            shed += 1;
        }
    }
    assert!(shed >= 1, "no idle connection was shed");

    // Every place taken by a client still sending its head: the one sending longest goes.
    let dawdling: Vec<TcpStream> = (0..web::MAX_CONNECTIONS)
        .map(|_| {
            let mut stream = connect(address);
            stream.write_all(b"GET / HTTP/1.1\r\n").unwrap();
            stream
        })
        .collect();
    thread::sleep(Duration::from_millis(300));
    let started = Instant::now();
    assert_eq!(exchange_with(address, "GET /api/bicycles HTTP/1.1", b"").status, 200);
    assert!(started.elapsed() < Duration::from_secs(2));
    thread::sleep(Duration::from_millis(200));
    let mut refused = 0;
    for mut stream in dawdling {
        if let Some(answer) = closed_now(&mut stream) {
            let message = parse_response(&answer).error(503);
            assert!(message.contains("maximum of 256 connections"), "{message}");
            refused += 1;
        }
    }
    assert!(refused >= 1, "no dawdling connection was shed");
    server.shut_down();
}
