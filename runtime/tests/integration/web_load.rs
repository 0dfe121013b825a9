//! A bounded load test on 127.0.0.1: 8 clients on kept-alive connections send 2 000
//! requests between them (the page, the library listing, analyses and malformed bodies);
//! no answer is a 5xx, each is the one expected, and the latencies' percentiles are printed.

use std::io::Write;
use std::thread;
use std::time::{Duration, Instant};

use crate::web_client::{connect, read_response, start_server};

const CLIENTS: usize = 8;
const REQUESTS_PER_CLIENT: usize = 250;

/// The requests cycled through, with the status each must get.
fn request(index: usize) -> (String, u16) {
    let post = |path: &str, body: &str| {
        format!(
            "POST {path} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
            body.len()
        )
    };
    match index % 10 {
        0 => (post("/api/analyse", r#"{"bicycle": "Benchmark", "check_speed": 5}"#), 200),
        1 => (post("/api/analyse", r#"{"geometry": {"trail": 1}}"#), 422),
        2 => (post("/api/analyse", r#"{"geometry": "#), 400),
        3 => ("GET /nowhere HTTP/1.1\r\nHost: x\r\n\r\n".to_string(), 404),
        4 | 5 => ("GET /api/bicycles HTTP/1.1\r\nHost: x\r\n\r\n".to_string(), 200),
        _ => ("GET /app.js HTTP/1.1\r\nHost: x\r\n\r\n".to_string(), 200),
    }
}

#[test]
fn eight_clients_get_two_thousand_answers_without_a_server_error() {
    let server = start_server();
    let address = server.address;
    let started = Instant::now();
    let clients: Vec<_> = (0..CLIENTS)
        .map(|client| {
            thread::spawn(move || {
                let mut stream = connect(address);
                let mut latencies = Vec::with_capacity(REQUESTS_PER_CLIENT);
                for k in 0..REQUESTS_PER_CLIENT {
                    let (request, expected) = request(client + k);
                    let sent = Instant::now();
                    stream.write_all(request.as_bytes()).expect("sent");
                    let response = read_response(&mut stream);
                    latencies.push(sent.elapsed());
                    assert!(response.status < 500, "a server error: {response:?}");
                    assert_eq!(response.status, expected, "{request}: {}", String::from_utf8_lossy(&response.body));
                    assert!(!response.closes, "kept alive");
                }
                latencies
            })
        })
        .collect();
    let mut latencies: Vec<Duration> = clients.into_iter().flat_map(|client| client.join().unwrap()).collect();
    let wall = started.elapsed();
    latencies.sort();
    let percentile = |p: f64| latencies[((latencies.len() - 1) as f64 * p).round() as usize];
    assert_eq!(latencies.len(), CLIENTS * REQUESTS_PER_CLIENT);
    println!(
        "web load: {} requests from {CLIENTS} clients in {wall:.2?} ({:.0}/s): p50 {:.2?}, p99 {:.2?}, max {:.2?}",
        latencies.len(),
        latencies.len() as f64 / wall.as_secs_f64(),
        percentile(0.5),
        percentile(0.99),
        percentile(1.0),
    );
    server.shut_down();
}
