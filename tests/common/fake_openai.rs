//! A real HTTP/1.1 server on 127.0.0.1:0 speaking the OpenAI chat-completions wire format
//! with scripted replies. Raw sockets (std::net) so a test can also send a lying
//! Content-Length, sleep past the client's timeout, echo the API key back in every
//! encoding, or accept a connection and never answer.
#![allow(dead_code)]

use base64::Engine as _;
use base64::engine::general_purpose::{STANDARD, STANDARD_NO_PAD, URL_SAFE, URL_SAFE_NO_PAD};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::Duration;

/// What the server does with one request, in arrival order.
#[derive(Debug, Clone)]
pub enum Scripted {
    /// A full response.
    Reply {
        status: u16,
        headers: Vec<(String, String)>,
        body: String,
    },
    /// Sleep, then answer as the inner step (the client has usually given up by then).
    Sleep { ms: u64, then: Box<Scripted> },
    /// Declare `declared_len` bytes, send `body`, close.
    Truncated { declared_len: usize, body: String },
    /// 500 whose body echoes the request's Authorization header (a leaky server).
    EchoAuth500,
    /// A reply echoing the request's bearer key in every encoding of `key_encodings`, some
    /// copies also `\uXXXX`-escaped on the wire. With `content`, a 200 completion whose
    /// content is the echo followed by `content`; without, `{"error": {"message": echo}}`.
    EchoKey {
        status: u16,
        content: Option<String>,
    },
    /// Reads the request and never answers; holds the connection until the client leaves.
    Silent,
}

impl Scripted {
    pub fn ok(content: &str) -> Self {
        Scripted::Reply {
            status: 200,
            headers: vec![],
            body: completion(content),
        }
    }
    pub fn status(status: u16, body: &str) -> Self {
        Scripted::Reply {
            status,
            headers: vec![],
            body: body.to_string(),
        }
    }
    pub fn with_header(self, name: &str, value: &str) -> Self {
        match self {
            Scripted::Reply {
                status,
                mut headers,
                body,
            } => {
                headers.push((name.to_string(), value.to_string()));
                Scripted::Reply {
                    status,
                    headers,
                    body,
                }
            }
            other => other,
        }
    }
}

/// A chat completion body carrying `content`, with usage.
pub fn completion(content: &str) -> String {
    json!({
        "id": "chatcmpl-test", "object": "chat.completion", "model": "fake",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 100 + content.len(), "completion_tokens": 7, "total_tokens": 107 + content.len()}
    })
    .to_string()
}

/// A completion answering with a native tool call.
pub fn tool_call_completion(name: &str, arguments: &Value) -> String {
    json!({
        "choices": [{"index": 0, "finish_reason": "tool_calls", "message": {"role": "assistant", "content": null,
            "tool_calls": [{"id": "call_1", "type": "function",
                            "function": {"name": name, "arguments": arguments.to_string()}}]}}],
        "usage": {"prompt_tokens": 50, "completion_tokens": 5}
    })
    .to_string()
}

/// One request as the server saw it.
#[derive(Debug, Clone)]
pub struct Captured {
    pub method: String,
    pub path: String,
    pub headers: Vec<(String, String)>,
    pub body: Vec<u8>,
}

impl Captured {
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    }
    pub fn json(&self) -> Value {
        serde_json::from_slice(&self.body).unwrap_or(Value::Null)
    }
    /// Number of `image_url` parts in the request's messages.
    pub fn image_count(&self) -> usize {
        let v = self.json();
        v["messages"]
            .as_array()
            .map(|ms| {
                ms.iter()
                    .filter_map(|m| m["content"].as_array())
                    .flatten()
                    .filter(|p| p["type"] == "image_url")
                    .count()
            })
            .unwrap_or(0)
    }
}

pub struct FakeOpenAi {
    pub addr: SocketAddr,
    captured: Arc<Mutex<Vec<Captured>>>,
    stop: Arc<AtomicBool>,
    flight: Arc<InFlight>,
}

/// Requests the server holds at once: counted from the moment a request is read until its
/// answer starts (a `Sleep` step's wait included), so a client limit that is kept never
/// shows as two, and two overlapping requests always do.
#[derive(Default)]
struct InFlight {
    now: AtomicUsize,
    peak: AtomicUsize,
}

impl FakeOpenAi {
    /// Starts the server; requests beyond the script get a 500 naming the exhaustion.
    pub fn start(script: Vec<Scripted>) -> Self {
        let script = Mutex::new(script.into_iter());
        Self::start_responder(move |_req: &Captured| {
            script
                .lock()
                .ok()
                .and_then(|mut s| s.next())
                .unwrap_or_else(|| Scripted::status(500, "fake server: script exhausted"))
        })
    }

    /// Starts the server with a function choosing each reply from the request (e.g. by
    /// the planner role its system prompt names). Called in arrival order, one at a time.
    pub fn start_responder(
        responder: impl Fn(&Captured) -> Scripted + Send + Sync + 'static,
    ) -> Self {
        let listener = TcpListener::bind("127.0.0.1:0").expect("bind loopback");
        let addr = listener.local_addr().expect("local addr");
        let captured = Arc::new(Mutex::new(Vec::new()));
        let stop = Arc::new(AtomicBool::new(false));
        let script: Arc<Responder> = Arc::new(Mutex::new(Box::new(responder)));
        let flight = Arc::new(InFlight::default());
        let (cap, st, fl) = (captured.clone(), stop.clone(), flight.clone());
        thread::spawn(move || {
            for stream in listener.incoming() {
                if st.load(Ordering::SeqCst) {
                    break;
                }
                let Ok(stream) = stream else { continue };
                let (cap, script, fl) = (cap.clone(), script.clone(), fl.clone());
                // One thread per connection so a sleeping reply does not stall retries.
                thread::spawn(move || serve(stream, &cap, &script, &fl));
            }
        });
        Self {
            addr,
            captured,
            stop,
            flight,
        }
    }

    /// The most requests the server held at once so far.
    pub fn peak_in_flight(&self) -> usize {
        self.flight.peak.load(Ordering::SeqCst)
    }

    /// `http://127.0.0.1:PORT/v1`.
    pub fn base_url(&self) -> String {
        format!("http://{}/v1", self.addr)
    }

    pub fn requests(&self) -> Vec<Captured> {
        self.captured.lock().map(|c| c.clone()).unwrap_or_default()
    }
}

impl Drop for FakeOpenAi {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        // Wake the accept loop so it sees the flag.
        let _ = TcpStream::connect_timeout(&self.addr, Duration::from_millis(50));
    }
}

type Responder = Mutex<Box<dyn Fn(&Captured) -> Scripted + Send + Sync>>;

fn serve(
    stream: TcpStream,
    captured: &Mutex<Vec<Captured>>,
    script: &Responder,
    flight: &InFlight,
) {
    let Some(req) = read_request(&stream) else {
        return;
    };
    let now = flight.now.fetch_add(1, Ordering::SeqCst) + 1;
    flight.peak.fetch_max(now, Ordering::SeqCst);
    // Take the step in arrival order, before recording, so order matches the script.
    let step = script.lock().ok().map(|r| r(&req));
    let auth = req.header("authorization").unwrap_or("").to_string();
    if let Ok(mut c) = captured.lock() {
        c.push(req);
    }
    let mut step = step.unwrap_or_else(|| Scripted::status(500, "fake server: responder poisoned"));
    while let Scripted::Sleep { ms, then } = step {
        thread::sleep(Duration::from_millis(ms));
        step = *then;
    }
    flight.now.fetch_sub(1, Ordering::SeqCst);
    respond(stream, step, &auth);
}

fn respond(mut stream: TcpStream, step: Scripted, auth: &str) {
    match step {
        Scripted::Reply {
            status,
            headers,
            body,
        } => {
            let mut head = format!(
                "HTTP/1.1 {status} {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n",
                reason(status),
                body.len()
            );
            for (k, v) in headers {
                head.push_str(&format!("{k}: {v}\r\n"));
            }
            head.push_str("\r\n");
            let _ = stream.write_all(head.as_bytes());
            let _ = stream.write_all(body.as_bytes());
            let _ = stream.flush();
        }
        Scripted::Sleep { ms, then } => {
            thread::sleep(Duration::from_millis(ms));
            respond(stream, *then, auth);
        }
        Scripted::Truncated { declared_len, body } => {
            let head = format!(
                "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: {declared_len}\r\nConnection: close\r\n\r\n"
            );
            let _ = stream.write_all(head.as_bytes());
            let _ = stream.write_all(body.as_bytes());
            let _ = stream.flush();
            let _ = stream.shutdown(std::net::Shutdown::Both);
        }
        Scripted::EchoKey { status, content } => {
            let key = auth.strip_prefix("Bearer ").unwrap_or(auth);
            respond(
                stream,
                Scripted::Reply {
                    status,
                    headers: vec![],
                    body: echo_body(key, status, content.as_deref()),
                },
                auth,
            );
        }
        Scripted::Silent => {
            // Until the client gives up and closes (read returns 0) or the socket errs.
            let _ = stream.set_read_timeout(None);
            let mut buf = [0u8; 1024];
            while matches!(stream.read(&mut buf), Ok(n) if n > 0) {}
        }
        Scripted::EchoAuth500 => {
            let body = format!("{{\"error\": \"upstream failed for header {auth}\"}}");
            respond(
                stream,
                Scripted::Reply {
                    status: 500,
                    headers: vec![],
                    body,
                },
                auth,
            );
        }
    }
}

/// The key as a leaky server may echo it: raw, JSON `\uXXXX`-escaped (every character, in
/// both cases, or only the `-`), URL-encoded (every byte, both cases, or only the
/// non-alphanumerics), base64 (both alphabets, padded or not) of the key, of `:key` and of
/// `user:key`, and as a Basic credential. A run folder must hold none of these.
pub fn key_encodings(key: &str) -> Vec<String> {
    let escape_all = |upper: bool| -> String {
        key.chars()
            .map(|c| {
                if upper {
                    format!("\\u{:04X}", c as u32)
                } else {
                    format!("\\u{:04x}", c as u32)
                }
            })
            .collect()
    };
    let percent = |all: bool| -> String {
        key.bytes()
            .map(|b| {
                if all || !b.is_ascii_alphanumeric() {
                    format!("%{b:02X}")
                } else {
                    (b as char).to_string()
                }
            })
            .collect()
    };
    let mut out = vec![
        key.to_string(),
        escape_all(false),
        escape_all(true),
        key.replace('-', "\\u002d"),
        percent(true),
        percent(true).to_lowercase(),
        percent(false),
    ];
    for plain in [key.to_string(), format!(":{key}"), format!("user:{key}")] {
        for engine in [&STANDARD, &URL_SAFE, &STANDARD_NO_PAD, &URL_SAFE_NO_PAD] {
            out.push(engine.encode(&plain));
        }
    }
    out.push(format!(
        "Basic {}",
        STANDARD.encode(format!("apikey:{key}"))
    ));
    out.sort();
    out.dedup();
    out
}

/// A body echoing `key`: its encodings as text, then the raw key once more escaped
/// character by character on the wire (a JSON reader decodes it back to the raw key).
fn echo_body(key: &str, status: u16, content: Option<&str>) -> String {
    let echo = format!("key echo: {}", key_encodings(key).join(" | "));
    let body = match content {
        Some(c) => completion(&format!("{echo}\n{c}")),
        None => json!({"error": {"message": echo, "code": status}}).to_string(),
    };
    let wire_escaped: String = key
        .chars()
        .map(|c| format!("\\u{:04x}", c as u32))
        .collect();
    body.replacen(key, &wire_escaped, 1)
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        401 => "Unauthorized",
        403 => "Forbidden",
        404 => "Not Found",
        429 => "Too Many Requests",
        500 => "Internal Server Error",
        503 => "Service Unavailable",
        _ => "Status",
    }
}

fn read_request(stream: &TcpStream) -> Option<Captured> {
    let _ = stream.set_read_timeout(Some(Duration::from_secs(5)));
    let mut reader = BufReader::new(stream);
    let mut line = String::new();
    reader.read_line(&mut line).ok()?;
    let mut it = line.split_whitespace();
    let method = it.next()?.to_string();
    let path = it.next()?.to_string();
    let mut headers = Vec::new();
    loop {
        let mut h = String::new();
        if reader.read_line(&mut h).ok()? == 0 {
            return None;
        }
        let h = h.trim_end();
        if h.is_empty() {
            break;
        }
        if let Some((k, v)) = h.split_once(':') {
            headers.push((k.trim().to_string(), v.trim().to_string()));
        }
    }
    let len = headers
        .iter()
        .find(|(k, _)| k.eq_ignore_ascii_case("content-length"))
        .and_then(|(_, v)| v.parse::<usize>().ok())
        .unwrap_or(0);
    let mut body = vec![0u8; len];
    reader.read_exact(&mut body).ok()?;
    Some(Captured {
        method,
        path,
        headers,
        body,
    })
}

/// A fresh directory under the system temp dir (removed by the caller if it wants).
pub fn temp_dir(tag: &str) -> std::path::PathBuf {
    static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::SeqCst);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    let dir = std::env::temp_dir().join(format!("hvln-{tag}-{}-{n}-{nanos}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("create temp dir");
    dir
}

/// A loopback port with nothing listening (bound, then released).
pub fn refused_port() -> u16 {
    let l = TcpListener::bind("127.0.0.1:0").expect("bind");
    let port = l.local_addr().expect("addr").port();
    drop(l);
    port
}
