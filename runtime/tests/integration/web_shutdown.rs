//! Graceful shutdown: on its signal the server stops accepting, closes idle connections,
//! finishes the requests it is answering and returns; `bikedyn serve` does so on SIGINT and
//! SIGTERM and exits with status 0.

use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Command, Stdio};
use std::thread;
use std::time::{Duration, Instant};

use crate::web_client::{closed_within, connect, exchange_with, read_response, start_server};

#[test]
fn a_shutdown_lets_the_request_being_answered_finish_and_closes_the_idle() {
    let server = start_server();
    let address = server.address;
    let mut idle = connect(address);
    // Long enough to be still answered at the shutdown, well within the grace even in a
    // debug build on a loaded machine.
    let body = r#"{"speed": 5, "duration": 10}"#;
    let mut busy = connect(address);
    let head = format!(
        "POST /api/simulate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
        body.len()
    );
    busy.write_all(head.as_bytes()).unwrap();
    let answered = thread::spawn(move || read_response(&mut busy));
    thread::sleep(Duration::from_millis(50));

    let started = Instant::now();
    server.shut_down();
    assert!(started.elapsed() < bikedyn::web::SHUTDOWN_GRACE, "serve returned after {:?}", started.elapsed());
    let response = answered.join().unwrap();
    assert_eq!((response.status, response.closes), (200, true), "the answer comes, announcing the close");
    assert_eq!(response.json()["t"].as_array().map(Vec::len), Some(501));
    let mut rest = Vec::new();
    assert!(closed_within(&mut idle, Duration::from_secs(1), &mut rest) && rest.is_empty());
    assert!(std::net::TcpStream::connect(address).is_err(), "no connection is accepted after the shutdown");
}

#[test]
fn bikedyn_serve_stops_on_sigint_and_sigterm() {
    for signal in ["INT", "TERM"] {
        let mut server = Command::new(env!("CARGO_BIN_EXE_bikedyn"))
            .args(["serve", "--port", "0"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("bikedyn serve starts");
        let mut stdout = BufReader::new(server.stdout.take().unwrap());
        let mut first = String::new();
        stdout.read_line(&mut first).unwrap();
        let address = first.split("http://").nth(1).and_then(|rest| rest.split('/').next()).expect("an address");
        let address = address.parse().expect("a socket address");
        assert_eq!(exchange_with(address, "GET /api/bicycles HTTP/1.1", b"").status, 200);
        let _idle = connect(address);

        let status = Command::new("kill").args([&format!("-{signal}"), &server.id().to_string()]).status().unwrap();
        assert!(status.success());
        let started = Instant::now();
        let exit = loop {
            if let Some(exit) = server.try_wait().unwrap() {
                break exit;
            }
            assert!(started.elapsed() < Duration::from_secs(5), "SIG{signal}: still running");
            thread::sleep(Duration::from_millis(20));
        };
        let mut rest = String::new();
        stdout.read_to_string(&mut rest).unwrap();
        let mut stderr = String::new();
        server.stderr.take().unwrap().read_to_string(&mut stderr).unwrap();
        assert!(exit.success(), "SIG{signal}: {exit:?}, {stderr}");
        assert_eq!((rest.as_str(), stderr.as_str()), ("Stopped.\n", ""), "SIG{signal}");
    }
}
