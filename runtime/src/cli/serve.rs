//! `bikedyn serve`: the designer page on a local web server.

use std::net::{IpAddr, Ipv4Addr, SocketAddr};

use bikedyn::web;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Port to listen on (0 picks a free one)
    #[arg(long, default_value_t = 8000, value_parser = parse_port, allow_negative_numbers = true)]
    pub port: u16,
    /// Address to listen on; the default, the loopback address, keeps the page to this computer
    #[arg(long, default_value_t = IpAddr::V4(Ipv4Addr::LOCALHOST))]
    pub host: IpAddr,
}

fn parse_port(text: &str) -> Result<u16, String> {
    text.trim()
        .parse::<u16>()
        .map_err(|_| format!("`{text}` is not a port: expected a whole number from 0 to 65535 (0 picks a free one)"))
}

pub fn run(args: &Args) -> Result<(), String> {
    let runtime = tokio::runtime::Runtime::new().map_err(|e| format!("cannot start the server: {e}"))?;
    runtime.block_on(async {
        let address = SocketAddr::new(args.host, args.port);
        let listener =
            tokio::net::TcpListener::bind(address).await.map_err(|e| format!("cannot listen on {address}: {e}"))?;
        let bound = listener.local_addr().map_err(|e| e.to_string())?;
        let shutdown = shutdown_signal().map_err(|e| format!("cannot watch for the shutdown signals: {e}"))?;
        if !args.host.is_loopback() {
            eprintln!("warning: listening on {bound}: other computers on the network can reach the page");
        }
        // The first line of stdout is the address, for scripts that start the server on port 0.
        outln!("Serving the bicycle designer on http://{bound}/ (stop with Ctrl-C)");
        super::output::flush()?;
        web::serve(listener, shutdown).await.map_err(|e| format!("the server stopped: {e}"))?;
        outln!("Stopped.");
        Ok(())
    })
}

/// Completes on the first SIGINT (Ctrl-C) or SIGTERM, the signals that ask the server to
/// shut down gracefully.
#[cfg(unix)]
fn shutdown_signal() -> std::io::Result<impl Future<Output = ()>> {
    use tokio::signal::unix::{SignalKind, signal};
    let mut interrupt = signal(SignalKind::interrupt())?;
    let mut terminate = signal(SignalKind::terminate())?;
    Ok(async move {
        tokio::select! {
            _ = interrupt.recv() => {}
            _ = terminate.recv() => {}
        }
    })
}

/// Completes on the first Ctrl-C.
#[cfg(not(unix))]
fn shutdown_signal() -> std::io::Result<impl Future<Output = ()>> {
    Ok(async {
        let _ = tokio::signal::ctrl_c().await;
    })
}
