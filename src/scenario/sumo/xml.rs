//! Streaming XML over plain or gzipped SUMO files, with errors that name the file and line.

use std::borrow::Cow;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use anyhow::{anyhow, bail, Context, Result};
use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Reader;

/// Opens a file as a byte stream, decompressing when it starts with the gzip magic bytes
/// (so `fcd.xml` that is really gzipped still reads).
fn open_stream(path: &Path) -> Result<Box<dyn BufRead>> {
    let f = File::open(path).with_context(|| format!("{}: cannot open", file_name(path)))?;
    let mut r = BufReader::with_capacity(1 << 16, f);
    let head = r
        .fill_buf()
        .with_context(|| format!("{}: cannot read", file_name(path)))?;
    if head.starts_with(&[0x1f, 0x8b]) {
        Ok(Box::new(BufReader::with_capacity(
            1 << 16,
            flate2::bufread::MultiGzDecoder::new(r),
        )))
    } else {
        Ok(Box::new(r))
    }
}

pub fn file_name(p: &Path) -> String {
    p.file_name().map_or_else(
        || p.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// 1-based line of a byte offset of the (decompressed) file; only used to word errors.
fn line_of(path: &Path, pos: u64) -> Option<u64> {
    let mut r = open_stream(path).ok()?.take(pos);
    let mut buf = [0u8; 1 << 16];
    let mut lines = 1u64;
    loop {
        let n = r.read(&mut buf).ok()?;
        if n == 0 {
            return Some(lines);
        }
        lines += buf[..n].iter().filter(|&&b| b == b'\n').count() as u64;
    }
}

/// Most bytes one XML event (an element with its attributes, a comment, a text run) may span:
/// quick-xml buffers an event whole, so without this one huge comment in a small gzipped file
/// would be held in memory whole. SUMO's largest elements (a long `<route edges>`) are kilobytes.
pub const MAX_EVENT_BYTES: u64 = 16 << 20;

/// A reader that fails once more than [`MAX_EVENT_BYTES`] are consumed since the last reset.
struct Bounded<R> {
    inner: R,
    since_reset: Arc<AtomicU64>,
}

impl<R: BufRead> Read for Bounded<R> {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        let n = {
            let buf = self.fill_buf()?;
            let n = buf.len().min(out.len());
            out[..n].copy_from_slice(&buf[..n]);
            n
        };
        self.consume(n);
        Ok(n)
    }
}

impl<R: BufRead> BufRead for Bounded<R> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        if self.since_reset.load(Ordering::Relaxed) > MAX_EVENT_BYTES {
            return Err(std::io::Error::other(format!(
                "one XML element, comment or text is longer than {} MiB",
                MAX_EVENT_BYTES >> 20
            )));
        }
        self.inner.fill_buf()
    }
    fn consume(&mut self, n: usize) {
        self.since_reset.fetch_add(n as u64, Ordering::Relaxed);
        self.inner.consume(n)
    }
}

/// One SUMO XML file being read event by event.
pub struct XmlFile {
    pub path: PathBuf,
    reader: Reader<Bounded<Box<dyn BufRead>>>,
    since_reset: Arc<AtomicU64>,
}

/// An element opening (`<a ...>` or `<a .../>`) or closing, with the name as bytes.
pub enum Tag<'a> {
    Open(BytesStart<'a>),
    Close(BytesEnd<'a>),
    Skip,
}

impl XmlFile {
    pub fn open(path: &Path) -> Result<Self> {
        let since_reset = Arc::new(AtomicU64::new(0));
        let mut reader = Reader::from_reader(Bounded {
            inner: open_stream(path)?,
            since_reset: since_reset.clone(),
        });
        reader.config_mut().expand_empty_elements = true;
        reader.config_mut().trim_text(true);
        Ok(Self {
            path: path.to_path_buf(),
            reader,
            since_reset,
        })
    }

    /// "fcd.xml line 12 (byte 345)" for the element last read.
    pub fn here(&self) -> String {
        self.at(self.reader.buffer_position())
    }

    fn at(&self, pos: u64) -> String {
        match line_of(&self.path, pos) {
            Some(l) => format!("{} line {l} (byte {pos})", file_name(&self.path)),
            None => format!("{} byte {pos}", file_name(&self.path)),
        }
    }

    /// The next event: an element start or end, `Skip` for text, comments and declarations,
    /// `None` at the end of the file. Empty elements come as an open followed by a close.
    pub fn next<'b>(&mut self, buf: &'b mut Vec<u8>) -> Result<Option<Tag<'b>>> {
        buf.clear();
        self.since_reset.store(0, Ordering::Relaxed);
        match self.reader.read_event_into(buf) {
            // A read error (a gzip stream cut short or with a bad trailer, an event over the
            // size bound) happens wherever the reader was, not at the start of an element.
            Err(quick_xml::Error::Io(e)) => bail!(
                "{}: cannot read past byte {} (of the decompressed stream): {e}",
                file_name(&self.path),
                self.reader.buffer_position()
            ),
            Err(e) => {
                let pos = self.reader.error_position();
                bail!("{}: malformed XML: {e}", self.at(pos))
            }
            Ok(Event::Eof) => Ok(None),
            Ok(Event::Start(s)) => Ok(Some(Tag::Open(s))),
            Ok(Event::End(e)) => Ok(Some(Tag::Close(e))),
            Ok(_) => Ok(Some(Tag::Skip)),
        }
    }
}

/// Attributes of one element, read on demand by name.
pub struct Attrs<'a, 'b> {
    el: &'a BytesStart<'b>,
    tag: &'a str,
}

impl<'a, 'b> Attrs<'a, 'b> {
    pub fn new(el: &'a BytesStart<'b>, tag: &'a str) -> Self {
        Self { el, tag }
    }

    /// The raw (still escaped) value; numbers and SUMO ids rarely need unescaping.
    pub fn raw(&self, name: &str) -> Result<Option<Cow<'a, [u8]>>> {
        for a in self.el.attributes().with_checks(false) {
            let a = a.map_err(|e| anyhow!("<{}>: bad attribute: {e}", self.tag))?;
            if a.key.as_ref() == name.as_bytes() {
                return Ok(Some(a.value));
            }
        }
        Ok(None)
    }

    pub fn str(&self, name: &str) -> Result<Option<String>> {
        let Some(v) = self.raw(name)? else {
            return Ok(None);
        };
        let s = std::str::from_utf8(&v)
            .map_err(|_| anyhow!("<{}>: attribute `{name}` is not UTF-8", self.tag))?;
        if s.contains('&') {
            Ok(Some(
                quick_xml::escape::unescape(s)
                    .map_err(|e| anyhow!("<{}>: attribute `{name}`: {e}", self.tag))?
                    .into_owned(),
            ))
        } else {
            Ok(Some(s.to_string()))
        }
    }

    pub fn req_str(&self, name: &str) -> Result<String> {
        self.str(name)?
            .ok_or_else(|| anyhow!("<{}>: missing attribute `{name}`", self.tag))
    }

    pub fn f64(&self, name: &str) -> Result<Option<f64>> {
        let Some(v) = self.raw(name)? else {
            return Ok(None);
        };
        let s = std::str::from_utf8(&v).unwrap_or("");
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .map(Some)
            .ok_or_else(|| {
                anyhow!(
                    "<{}>: attribute `{name}` = {s:?} is not a finite number",
                    self.tag
                )
            })
    }

    pub fn req_f64(&self, name: &str) -> Result<f64> {
        self.f64(name)?
            .ok_or_else(|| anyhow!("<{}>: missing attribute `{name}`", self.tag))
    }
}

/// Parses a SUMO shape "x,y x,y ..." (a third z coordinate is ignored).
pub fn parse_shape(s: &str) -> Result<Vec<[f64; 2]>> {
    let mut out = Vec::new();
    for p in s.split_ascii_whitespace() {
        let mut it = p.split(',');
        let (Some(x), Some(y)) = (it.next(), it.next()) else {
            bail!("point {p:?} is not x,y");
        };
        let num = |v: &str| v.parse::<f64>().ok().filter(|x| x.is_finite());
        let x = num(x).ok_or_else(|| anyhow!("point {p:?}: x is not a finite number"))?;
        let y = num(y).ok_or_else(|| anyhow!("point {p:?}: y is not a finite number"))?;
        out.push([x, y]);
    }
    Ok(out)
}
