//! Streaming XML over plain or gzipped SUMO files, with errors that name the file and line.

use std::borrow::Cow;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};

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

/// One SUMO XML file being read event by event.
pub struct XmlFile {
    pub path: PathBuf,
    reader: Reader<Box<dyn BufRead>>,
}

/// An element opening (`<a ...>` or `<a .../>`) or closing, with the name as bytes.
pub enum Tag<'a> {
    Open(BytesStart<'a>),
    Close(BytesEnd<'a>),
    Skip,
}

impl XmlFile {
    pub fn open(path: &Path) -> Result<Self> {
        let mut reader = Reader::from_reader(open_stream(path)?);
        reader.config_mut().expand_empty_elements = true;
        reader.config_mut().trim_text(true);
        Ok(Self {
            path: path.to_path_buf(),
            reader,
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
        match self.reader.read_event_into(buf) {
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
            .map(Some)
            .map_err(|_| anyhow!("<{}>: attribute `{name}` = {s:?} is not a number", self.tag))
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
        let x: f64 = x
            .parse()
            .map_err(|_| anyhow!("point {p:?}: x is not a number"))?;
        let y: f64 = y
            .parse()
            .map_err(|_| anyhow!("point {p:?}: y is not a number"))?;
        out.push([x, y]);
    }
    Ok(out)
}
