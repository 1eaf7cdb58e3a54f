//! A real `redis-server` (Debian's `redis-server` package) on a free loopback port, for the
//! tests of several replicas: never a mock. Without the binary the tests that need it say so
//! and pass, unless `TESTS_REQUIRE_REDIS=1` (set by `.ci/run`, which installs it), where
//! its absence fails them.

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A running `redis-server`, killed when dropped.
pub struct RedisServer {
    child: Child,
    /// `127.0.0.1:PORT`.
    pub addr: String,
    dir: tempfile::TempDir,
}

impl RedisServer {
    /// Starts one (no persistence), or `None` (with a note) where `redis-server` is not
    /// installed and not required.
    pub fn start() -> Option<RedisServer> {
        let found = Command::new("redis-server")
            .arg("--version")
            .stdout(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !found {
            assert!(
                std::env::var("TESTS_REQUIRE_REDIS").as_deref() != Ok("1"),
                "redis-server is not installed (apt-get install redis-server) and \
                 TESTS_REQUIRE_REDIS=1"
            );
            eprintln!("skipped: redis-server is not installed (apt-get install redis-server)");
            return None;
        }
        let dir = tempfile::tempdir().expect("temp dir");
        let addr = super::free_addr();
        let child = spawn(&addr, dir.path());
        Some(RedisServer { child, addr, dir })
    }

    /// Kills it and starts a new one on the same port, empty (a restart without persistence).
    pub fn restart(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        self.child = spawn(&self.addr, self.dir.path());
    }

    /// `redis://ADDR/`.
    pub fn url(&self) -> String {
        format!("redis://{}/", self.addr)
    }
}

impl Drop for RedisServer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts `redis-server` on `addr` (no persistence) and waits until it listens.
fn spawn(addr: &str, dir: &std::path::Path) -> Child {
    let port = addr.rsplit(':').next().expect("port").to_string();
    let child = Command::new("redis-server")
        .args([
            "--bind",
            "127.0.0.1",
            "--port",
            &port,
            "--save",
            "",
            "--appendonly",
            "no",
        ])
        .arg("--dir")
        .arg(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("redis-server starts");
    let started = Instant::now();
    while std::net::TcpStream::connect(addr).is_err() {
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "redis-server did not listen on {addr} within 10 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    child
}
