//! A Python pickle reader that executes nothing.
//!
//! It runs the pickle stack machine (protocols 2-5, binary opcodes) over an in-memory byte
//! buffer and builds plain values: `None`, bools, ints, floats, strings, bytes, lists, tuples,
//! dicts, sets, and numpy arrays. The only globals a stream may name are numpy's own array
//! machinery: `numpy.core.multiarray._reconstruct`, `numpy.ndarray`, `numpy.dtype` (what
//! protocols 2-4 write for an array), `numpy.core.numeric._frombuffer` (what protocol 5, Python
//! 3.14's default, writes instead) and `numpy.core.multiarray.scalar` (numpy scalars, e.g. in
//! ScenarioNet's summaries), each also in numpy 2's `numpy._core` spelling; and
//! `collections.defaultdict` with a builtin type (`builtins.int`, ...) as its factory, which
//! ScenarioNet itself writes (`metadata.number_summary.num_moving_objects_each_type`) and which
//! becomes a plain dict (the factory is never called; a builtin type anywhere else is refused).
//! They
//! are not looked up or called, `REDUCE`/`BUILD` on them are interpreted here. Any other global
//! (`os.system`, `builtins.eval`, a class) is an error naming it, raised when the opcode is read,
//! before anything else happens.
//!
//! Malformed input of any kind (truncation, a flipped byte, a wrong type on the stack, a memo
//! miss, a wrong numpy dtype, a huge length) is an `Err` naming the byte offset; nothing panics,
//! and allocations are bounded by the input size (lengths are checked against the bytes left;
//! shared sub-objects are expanded against a node budget, cyclic ones against a depth limit).

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use anyhow::{anyhow, bail, Result};

/// A value read from a pickle.
#[derive(Debug, Clone, PartialEq)]
pub enum Py {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
    Bytes(Vec<u8>),
    List(Vec<Py>),
    Tuple(Vec<Py>),
    /// Insertion order as in the stream (Python dicts are ordered).
    Dict(Vec<(Py, Py)>),
    Set(Vec<Py>),
    Array(NdArray),
}

/// A numpy array: its shape, element type and the elements in C (row-major) order.
#[derive(Debug, Clone, PartialEq)]
pub struct NdArray {
    pub shape: Vec<usize>,
    pub dtype: Dtype,
    pub data: ArrayData,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ArrayData {
    /// Numbers and bools, in C order, already decoded.
    Num(Vec<f64>),
    /// Fixed-width unicode (`<U8`) elements.
    Str(Vec<String>),
    /// Object arrays (`dtype=object`): the pickled elements.
    Obj(Vec<Py>),
    /// A dtype we do not decode (complex, datetime, structured, ...): the array is kept so the
    /// reader of a field can say which field has the wrong dtype.
    Unsupported,
}

/// A numpy dtype: kind `b` (bool), `i`, `u`, `f`, `U` (unicode), `O` (object), or `?` for one
/// we do not decode (then `descr` says which).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Dtype {
    pub kind: char,
    /// Bytes per element (for `U`: 4 per character).
    pub size: usize,
    pub little_endian: bool,
    /// numpy's type string, e.g. `f4`, `c8`, `M8`.
    pub descr: String,
}

impl Dtype {
    /// numpy's name for it, e.g. `float32`.
    pub fn name(&self) -> String {
        match self.kind {
            'b' => "bool".into(),
            'i' => format!("int{}", self.size * 8),
            'u' => format!("uint{}", self.size * 8),
            'f' => format!("float{}", self.size * 8),
            'U' => format!("<U{}", self.size / 4),
            'O' => "object".into(),
            _ => match self.descr.as_str() {
                "c8" => "complex64".into(),
                "c16" => "complex128".into(),
                d => format!("`{d}`"),
            },
        }
    }

    fn parse(name: &str) -> Dtype {
        let mut chars = name.chars();
        let k = chars.next().unwrap_or(' ');
        let digits: Option<usize> = chars.as_str().parse().ok();
        let (kind, size) = match (name, k, digits) {
            ("b1" | "?" | "bool", _, _) => ('b', 1),
            ("O" | "O4" | "O8" | "object", _, _) => ('O', 8),
            (_, 'i' | 'u', Some(n @ (1 | 2 | 4 | 8))) | (_, 'f', Some(n @ (2 | 4 | 8))) => (k, n),
            (_, 'U', Some(n)) if n < (1 << 20) => ('U', n * 4),
            _ => ('?', digits.unwrap_or(0)),
        };
        Dtype {
            kind,
            size,
            little_endian: true,
            descr: name.to_string(),
        }
    }
}

impl NdArray {
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The elements as numbers (bools are 0/1); `None` for string and object arrays.
    pub fn numbers(&self) -> Option<&[f64]> {
        match &self.data {
            ArrayData::Num(v) => Some(v),
            _ => None,
        }
    }
}

impl Py {
    /// A short name of the value's Python type, for error messages.
    pub fn type_name(&self) -> String {
        match self {
            Py::None => "None".into(),
            Py::Bool(_) => "bool".into(),
            Py::Int(_) => "int".into(),
            Py::Float(_) => "float".into(),
            Py::Str(_) => "str".into(),
            Py::Bytes(_) => "bytes".into(),
            Py::List(_) => "list".into(),
            Py::Tuple(_) => "tuple".into(),
            Py::Dict(_) => "dict".into(),
            Py::Set(_) => "set".into(),
            Py::Array(a) => format!("ndarray {} {:?}", a.dtype.name(), a.shape),
        }
    }

    /// Looks a string key up in a dict; `None` for a missing key or a non-dict.
    pub fn get(&self, key: &str) -> Option<&Py> {
        match self {
            Py::Dict(items) => items
                .iter()
                .find(|(k, _)| matches!(k, Py::Str(s) if s == key))
                .map(|(_, v)| v),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Py::Str(s) => Some(s),
            _ => None,
        }
    }

    /// Ints, floats, bools and one-element numeric arrays as a number.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Py::Int(i) => Some(*i as f64),
            Py::Float(f) => Some(*f),
            Py::Bool(b) => Some(*b as u8 as f64),
            Py::Array(a) if a.len() == 1 => a.numbers().map(|v| v[0]),
            _ => None,
        }
    }

    /// The items of a list, tuple or set.
    pub fn as_seq(&self) -> Option<&[Py]> {
        match self {
            Py::List(v) | Py::Tuple(v) | Py::Set(v) => Some(v),
            Py::Array(NdArray {
                data: ArrayData::Obj(v),
                ..
            }) => Some(v),
            _ => None,
        }
    }
}

/// Parses a whole pickle stream (everything up to its `STOP`) into a value.
pub fn parse(bytes: &[u8]) -> Result<Py> {
    let mut m = Machine {
        buf: bytes,
        pos: 0,
        stack: Vec::new(),
        marks: Vec::new(),
        memo: HashMap::new(),
    };
    let top = m.run()?;
    let mut budget = NODE_BUDGET.max(bytes.len() as u64 * 4);
    to_py(&top, 0, &mut budget)
}

/// How many values (array elements count as one per 8) one stream may expand to: a guard
/// against memo references that share one list many times over (2^30 copies from 30 lines).
const NODE_BUDGET: u64 = 50_000_000;
const MAX_DEPTH: usize = 200;

/// The machine's own values: containers are shared (the memo refers to the same object the
/// stack does, as in Python, so a memoised empty list filled later is seen filled).
#[derive(Debug, Clone)]
enum V {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(Rc<str>),
    Bytes(Rc<[u8]>),
    Tuple(Rc<[V]>),
    List(Rc<RefCell<Vec<V>>>),
    Dict(Rc<RefCell<Vec<(V, V)>>>),
    Set(Rc<RefCell<Vec<V>>>),
    Global(Global),
    Obj(Rc<RefCell<Obj>>),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Global {
    Reconstruct,
    NdArrayClass,
    DtypeClass,
    Scalar,
    FromBuffer,
    DefaultDict,
    /// `builtins.int` and friends: only accepted as a defaultdict's factory.
    BuiltinType,
}

#[derive(Debug)]
enum Obj {
    /// `_reconstruct(ndarray, (0,), b'b')`, waiting for its `BUILD`.
    PendingArray,
    Array {
        shape: Vec<usize>,
        dtype: V,
        fortran: bool,
        data: V,
    },
    /// `dtype('f4', False, True)`; the byte order (and any fields) arrive with `BUILD`.
    Dtype {
        name: String,
        order: char,
        structured: bool,
    },
}

struct Machine<'a> {
    buf: &'a [u8],
    pos: usize,
    stack: Vec<V>,
    marks: Vec<usize>,
    memo: HashMap<u32, V>,
}

fn allowed_global(module: &str, name: &str) -> Option<Global> {
    let multiarray = matches!(module, "numpy.core.multiarray" | "numpy._core.multiarray");
    match (module, name) {
        (_, "_reconstruct") if multiarray => Some(Global::Reconstruct),
        (_, "scalar") if multiarray => Some(Global::Scalar),
        ("numpy.core.numeric" | "numpy._core.numeric", "_frombuffer") => Some(Global::FromBuffer),
        ("numpy", "ndarray") => Some(Global::NdArrayClass),
        ("numpy", "dtype") => Some(Global::DtypeClass),
        ("collections", "defaultdict") => Some(Global::DefaultDict),
        (
            "builtins" | "__builtin__",
            "int" | "float" | "list" | "dict" | "set" | "str" | "bool" | "tuple",
        ) => Some(Global::BuiltinType),
        _ => None,
    }
}

impl<'a> Machine<'a> {
    fn err<T>(&self, at: usize, msg: impl std::fmt::Display) -> Result<T> {
        Err(anyhow!("pickle byte {at}: {msg}"))
    }

    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8]> {
        let left = self.buf.len() - self.pos;
        if n > left {
            return self.err(
                self.pos,
                format!("truncated: {what} needs {n} bytes, {left} left"),
            );
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    fn u8(&mut self, what: &str) -> Result<u8> {
        Ok(self.take(1, what)?[0])
    }

    fn u32(&mut self, what: &str) -> Result<u32> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }

    fn u64(&mut self, what: &str) -> Result<u64> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }

    fn line(&mut self, what: &str) -> Result<&'a str> {
        let rest = &self.buf[self.pos..];
        let Some(end) = rest.iter().position(|&b| b == b'\n') else {
            return self.err(self.pos, format!("truncated: {what} has no end of line"));
        };
        let s = std::str::from_utf8(&rest[..end])
            .map_err(|_| anyhow!("pickle byte {}: {what} is not UTF-8", self.pos))?;
        self.pos += end + 1;
        Ok(s)
    }

    fn pop(&mut self, at: usize) -> Result<V> {
        match self.stack.pop() {
            Some(v) => Ok(v),
            None => self.err(at, "stack underflow"),
        }
    }

    fn top(&mut self, at: usize) -> Result<&mut V> {
        match self.stack.last_mut() {
            Some(v) => Ok(v),
            None => Err(anyhow!("pickle byte {at}: stack underflow")),
        }
    }

    fn pop_mark(&mut self, at: usize) -> Result<Vec<V>> {
        let Some(m) = self.marks.pop() else {
            return self.err(at, "no MARK on the stack");
        };
        if m > self.stack.len() {
            return self.err(at, "MARK above the stack top");
        }
        Ok(self.stack.split_off(m))
    }

    fn memo_get(&self, at: usize, k: u32) -> Result<V> {
        match self.memo.get(&k) {
            Some(v) => Ok(v.clone()),
            None => self.err(at, format!("memo entry {k} was never stored")),
        }
    }

    fn memo_put(&mut self, at: usize, k: u32) -> Result<()> {
        let v = match self.stack.last() {
            Some(v) => v.clone(),
            None => return self.err(at, "stack underflow"),
        };
        self.memo.insert(k, v);
        Ok(())
    }

    fn push_str(&mut self, at: usize, b: &[u8]) -> Result<()> {
        match std::str::from_utf8(b) {
            Ok(s) => {
                self.stack.push(V::Str(s.into()));
                Ok(())
            }
            Err(_) => self.err(at, "string is not valid UTF-8"),
        }
    }

    fn global(&mut self, at: usize, module: &str, name: &str) -> Result<()> {
        match allowed_global(module, name) {
            Some(g) => {
                self.stack.push(V::Global(g));
                Ok(())
            }
            None => self.err(
                at,
                format!(
                    "global `{module}.{name}` is not allowed: only numpy's array globals (and \
                     collections.defaultdict) may appear in a scene pickle, and nothing in a \
                     pickle is ever executed"
                ),
            ),
        }
    }

    /// Runs to `STOP`. Each opcode family has its own method, which says whether the opcode
    /// was one of its own.
    fn run(&mut self) -> Result<V> {
        loop {
            let at = self.pos;
            let op = self.u8("an opcode")?;
            if op == b'.' {
                return self.pop(at);
            }
            let known = self.stack_op(at, op)?
                || self.number_op(at, op)?
                || self.string_op(at, op)?
                || self.container_op(at, op)?
                || self.object_op(at, op)?;
            if !known {
                return self.err(
                    at,
                    format!("opcode 0x{op:02x} is not supported (not a protocol 2-5 data pickle, or corrupt)"),
                );
            }
        }
    }

    /// Framing, marks, stack and memo.
    fn stack_op(&mut self, at: usize, op: u8) -> Result<bool> {
        match op {
            0x80 => {
                let p = self.u8("PROTO")?;
                if p > 5 {
                    return self.err(at, format!("pickle protocol {p} (this reader knows 2-5)"));
                }
            }
            0x95 => {
                self.u64("FRAME")?;
            }
            b'(' => self.marks.push(self.stack.len()),
            b'0' => {
                self.pop(at)?;
            }
            b'1' => {
                self.pop_mark(at)?;
            }
            b'2' => {
                let v = self.top(at)?.clone();
                self.stack.push(v);
            }
            0x94 => {
                let k = self.memo.len() as u32;
                self.memo_put(at, k)?;
            }
            b'q' => {
                let k = self.u8("BINPUT")? as u32;
                self.memo_put(at, k)?;
            }
            b'r' => {
                let k = self.u32("LONG_BINPUT")?;
                self.memo_put(at, k)?;
            }
            b'h' => {
                let k = self.u8("BINGET")? as u32;
                let v = self.memo_get(at, k)?;
                self.stack.push(v);
            }
            b'j' => {
                let k = self.u32("LONG_BINGET")?;
                let v = self.memo_get(at, k)?;
                self.stack.push(v);
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// `None`, bools, ints and floats.
    fn number_op(&mut self, at: usize, op: u8) -> Result<bool> {
        match op {
            b'N' => self.stack.push(V::None),
            0x88 => self.stack.push(V::Bool(true)),
            0x89 => self.stack.push(V::Bool(false)),
            b'J' => {
                let v = i32::from_le_bytes(self.take(4, "BININT")?.try_into().unwrap());
                self.stack.push(V::Int(v as i64));
            }
            b'K' => {
                let v = self.u8("BININT1")?;
                self.stack.push(V::Int(v as i64));
            }
            b'M' => {
                let b = self.take(2, "BININT2")?;
                self.stack
                    .push(V::Int(u16::from_le_bytes([b[0], b[1]]) as i64));
            }
            0x8a | 0x8b => {
                let v = self.long(at, op)?;
                self.stack.push(V::Int(v));
            }
            b'G' => {
                let b = self.take(8, "BINFLOAT")?;
                self.stack
                    .push(V::Float(f64::from_be_bytes(b.try_into().unwrap())));
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// `LONG1` / `LONG4`: a little-endian two's-complement integer, at most 8 bytes of it.
    fn long(&mut self, at: usize, op: u8) -> Result<i64> {
        let n = if op == 0x8a {
            self.u8("LONG1")? as usize
        } else {
            self.u32("LONG4")? as usize
        };
        let b = self.take(n, "LONG")?;
        if n > 8 {
            return self.err(at, format!("integer of {n} bytes is too large"));
        }
        let mut v: i64 = 0;
        for (i, &x) in b.iter().enumerate() {
            v |= (x as i64) << (8 * i);
        }
        if n > 0 && n < 8 && b[n - 1] & 0x80 != 0 {
            v -= 1i64 << (8 * n);
        }
        Ok(v)
    }

    /// Strings and bytes.
    fn string_op(&mut self, at: usize, op: u8) -> Result<bool> {
        match op {
            0x8c => {
                let n = self.u8("SHORT_BINUNICODE")? as usize;
                let b = self.take(n, "SHORT_BINUNICODE")?;
                self.push_str(at, b)?;
            }
            b'X' => {
                let n = self.u32("BINUNICODE")? as usize;
                let b = self.take(n, "BINUNICODE")?;
                self.push_str(at, b)?;
            }
            0x8d => {
                let n = self.u64("BINUNICODE8")?;
                let b = self.take(usize::try_from(n).unwrap_or(usize::MAX), "BINUNICODE8")?;
                self.push_str(at, b)?;
            }
            b'C' | b'B' | 0x8e | 0x96 => {
                let n = match op {
                    b'C' => self.u8("SHORT_BINBYTES")? as u64,
                    b'B' => self.u32("BINBYTES")? as u64,
                    _ => self.u64("BINBYTES8")?,
                };
                let b = self.take(usize::try_from(n).unwrap_or(usize::MAX), "bytes")?;
                self.stack.push(V::Bytes(b.into()));
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// Building and filling tuples, lists, dicts and sets.
    fn container_op(&mut self, at: usize, op: u8) -> Result<bool> {
        match op {
            b'}' => self.stack.push(V::Dict(Default::default())),
            b']' => self.stack.push(V::List(Default::default())),
            b')' => self.stack.push(V::Tuple(Rc::from(Vec::new()))),
            0x8f => self.stack.push(V::Set(Default::default())),
            b't' => {
                let items = self.pop_mark(at)?;
                self.stack.push(V::Tuple(items.into()));
            }
            0x85..=0x87 => {
                let n = (op - 0x84) as usize;
                if self.stack.len() < n {
                    return self.err(at, "stack underflow");
                }
                let items = self.stack.split_off(self.stack.len() - n);
                self.stack.push(V::Tuple(items.into()));
            }
            b'l' => {
                let items = self.pop_mark(at)?;
                self.stack.push(V::List(Rc::new(RefCell::new(items))));
            }
            0x91 => {
                let items = self.pop_mark(at)?;
                self.stack.push(V::Set(Rc::new(RefCell::new(items))));
            }
            b'd' => {
                let items = self.pop_mark(at)?;
                let pairs = self.pairs(at, items)?;
                self.stack.push(V::Dict(Rc::new(RefCell::new(pairs))));
            }
            b'a' => {
                let v = self.pop(at)?;
                self.extend_list(at, vec![v])?;
            }
            b'e' => {
                let items = self.pop_mark(at)?;
                self.extend_list(at, items)?;
            }
            0x90 => {
                let items = self.pop_mark(at)?;
                match self.top(at)? {
                    V::Set(s) => s.borrow_mut().extend(items),
                    other => {
                        let t = vname(other);
                        return self.err(at, format!("ADDITEMS on a {t}"));
                    }
                }
            }
            b's' => {
                let v = self.pop(at)?;
                let k = self.pop(at)?;
                self.extend_dict(at, vec![(k, v)])?;
            }
            b'u' => {
                let items = self.pop_mark(at)?;
                let pairs = self.pairs(at, items)?;
                self.extend_dict(at, pairs)?;
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// Globals (checked against the allow-list as they are read), `REDUCE` and `BUILD`.
    fn object_op(&mut self, at: usize, op: u8) -> Result<bool> {
        match op {
            b'c' => {
                let module = self.line("GLOBAL module")?;
                let name = self.line("GLOBAL name")?;
                self.global(at, module, name)?;
            }
            0x93 => {
                let name = self.pop(at)?;
                let module = self.pop(at)?;
                match (&module, &name) {
                    (V::Str(m), V::Str(n)) => {
                        let (m, n) = (m.clone(), n.clone());
                        self.global(at, &m, &n)?;
                    }
                    _ => return self.err(at, "STACK_GLOBAL needs two strings"),
                }
            }
            b'R' => {
                let args = self.pop(at)?;
                let callable = self.pop(at)?;
                let v = self.reduce(at, callable, args)?;
                self.stack.push(v);
            }
            b'b' => {
                let state = self.pop(at)?;
                let obj = self.top(at)?.clone();
                self.build(at, obj, state)?;
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    fn pairs(&self, at: usize, items: Vec<V>) -> Result<Vec<(V, V)>> {
        if !items.len().is_multiple_of(2) {
            return self.err(at, "odd number of items for a dict");
        }
        let mut out = Vec::with_capacity(items.len() / 2);
        let mut it = items.into_iter();
        while let (Some(k), Some(v)) = (it.next(), it.next()) {
            out.push((k, v));
        }
        Ok(out)
    }

    fn extend_list(&mut self, at: usize, items: Vec<V>) -> Result<()> {
        match self.top(at)? {
            V::List(l) => {
                l.borrow_mut().extend(items);
                Ok(())
            }
            other => {
                let t = vname(other);
                self.err(at, format!("APPEND on a {t}"))
            }
        }
    }

    fn extend_dict(&mut self, at: usize, pairs: Vec<(V, V)>) -> Result<()> {
        match self.top(at)? {
            V::Dict(d) => {
                let mut d = d.borrow_mut();
                for (k, v) in pairs {
                    // A repeated key replaces the value, as in Python. (The search is linear;
                    // past a few thousand keys, more than any scene dict has, keys are appended.)
                    let found = if d.len() < 4096 {
                        d.iter_mut().find(|(k2, _)| same_key(k2, &k))
                    } else {
                        None
                    };
                    match found {
                        Some(slot) => slot.1 = v,
                        None => d.push((k, v)),
                    }
                }
                Ok(())
            }
            other => {
                let t = vname(other);
                self.err(at, format!("SETITEM on a {t}"))
            }
        }
    }

    fn reduce(&mut self, at: usize, callable: V, args: V) -> Result<V> {
        let V::Tuple(args) = args else {
            return self.err(
                at,
                format!("REDUCE arguments are a {}, not a tuple", vname(&args)),
            );
        };
        match callable {
            V::Global(Global::Reconstruct) => {
                if !matches!(args.first(), Some(V::Global(Global::NdArrayClass))) {
                    return self.err(at, "_reconstruct of something other than numpy.ndarray");
                }
                Ok(V::Obj(Rc::new(RefCell::new(Obj::PendingArray))))
            }
            V::Global(Global::DtypeClass) => match args.first() {
                Some(V::Str(name)) => Ok(V::Obj(Rc::new(RefCell::new(Obj::Dtype {
                    name: name.to_string(),
                    order: '=',
                    structured: false,
                })))),
                _ => self.err(at, "numpy.dtype() without a type name"),
            },
            V::Global(Global::DefaultDict) => match &args[..] {
                [] | [V::None] | [V::Global(Global::BuiltinType)] => {
                    Ok(V::Dict(Default::default()))
                }
                _ => self.err(
                    at,
                    "collections.defaultdict with a factory other than a builtin type",
                ),
            },
            V::Global(Global::FromBuffer) => {
                // _frombuffer(buffer, dtype, shape, order)
                let [data @ V::Bytes(_), dtype, V::Tuple(dims), order] = &args[..] else {
                    return self.err(at, "numpy _frombuffer() needs (bytes, dtype, shape, order)");
                };
                let shape = self.shape(at, dims)?;
                let fortran = matches!(order, V::Str(o) if &**o == "F");
                Ok(V::Obj(Rc::new(RefCell::new(Obj::Array {
                    shape,
                    dtype: dtype.clone(),
                    fortran,
                    data: data.clone(),
                }))))
            }
            V::Global(Global::Scalar) => {
                let (Some(dt), Some(V::Bytes(b))) = (args.first(), args.get(1)) else {
                    return self.err(at, "numpy scalar() needs a dtype and bytes");
                };
                let dt = dtype_of(dt).map_err(|e| anyhow!("pickle byte {at}: {e}"))?;
                if b.len() != dt.size {
                    return self.err(
                        at,
                        format!("numpy {} scalar of {} bytes", dt.name(), b.len()),
                    );
                }
                Ok(match dt.kind {
                    '?' => return self.err(at, format!("numpy {} scalar", dt.name())),
                    'f' => V::Float(decode(&dt, b)),
                    'b' => V::Bool(b[0] != 0),
                    'i' | 'u' => V::Int(decode(&dt, b) as i64),
                    _ => return self.err(at, format!("numpy {} scalar", dt.name())),
                })
            }
            other => self.err(
                at,
                format!("REDUCE of a {}, which cannot be called", vname(&other)),
            ),
        }
    }

    fn shape(&self, at: usize, dims: &[V]) -> Result<Vec<usize>> {
        let mut sh = Vec::with_capacity(dims.len());
        for d in dims {
            match d {
                V::Int(n) if *n >= 0 => sh.push(*n as usize),
                _ => return self.err(at, "ndarray shape holds a non-size"),
            }
        }
        Ok(sh)
    }

    fn build(&mut self, at: usize, obj: V, state: V) -> Result<()> {
        let V::Obj(cell) = obj else {
            return self.err(at, format!("BUILD on a {}", vname(&obj)));
        };
        let V::Tuple(st) = state else {
            return self.err(
                at,
                format!("BUILD state is a {}, not a tuple", vname(&state)),
            );
        };
        let mut o = cell.borrow_mut();
        match &mut *o {
            Obj::PendingArray => {
                // ndarray.__setstate__((version, shape, dtype, is_fortran, data))
                let (shape, dtype, fortran, data) = match &st[..] {
                    [V::Int(_), s, d, f, x] => (s, d, f, x),
                    [s, d, f, x] => (s, d, f, x),
                    _ => {
                        return self.err(
                            at,
                            "ndarray state is not (version, shape, dtype, fortran, data)",
                        )
                    }
                };
                let V::Tuple(dims) = shape else {
                    return self.err(at, "ndarray shape is not a tuple");
                };
                let sh = self.shape(at, dims)?;
                let fortran = match fortran {
                    V::Bool(b) => *b,
                    V::Int(i) => *i != 0,
                    _ => return self.err(at, "ndarray fortran flag is not a bool"),
                };
                *o = Obj::Array {
                    shape: sh,
                    dtype: dtype.clone(),
                    fortran,
                    data: data.clone(),
                };
                Ok(())
            }
            Obj::Dtype {
                order, structured, ..
            } => {
                // dtype.__setstate__((version, byteorder, subarray, names, fields, elsize, align, flags))
                match st.get(1) {
                    Some(V::Str(s)) if matches!(&**s, "<" | ">" | "|" | "=") => {
                        *order = s.chars().next().unwrap();
                    }
                    _ => return self.err(at, "numpy dtype state without a byte order"),
                }
                // A sub-array or structured dtype (fields): kept, reported by the field's reader.
                *structured = st.get(2).is_some_and(|v| !matches!(v, V::None))
                    || st.get(3).is_some_and(|v| !matches!(v, V::None));
                Ok(())
            }
            Obj::Array { .. } => self.err(at, "BUILD on an array that is already built"),
        }
    }
}

fn same_key(a: &V, b: &V) -> bool {
    match (a, b) {
        (V::Str(x), V::Str(y)) => x == y,
        (V::Int(x), V::Int(y)) => x == y,
        (V::Bool(x), V::Bool(y)) => x == y,
        (V::Bytes(x), V::Bytes(y)) => x == y,
        (V::None, V::None) => true,
        _ => false,
    }
}

fn vname(v: &V) -> &'static str {
    match v {
        V::None => "None",
        V::Bool(_) => "bool",
        V::Int(_) => "int",
        V::Float(_) => "float",
        V::Str(_) => "str",
        V::Bytes(_) => "bytes",
        V::Tuple(_) => "tuple",
        V::List(_) => "list",
        V::Dict(_) => "dict",
        V::Set(_) => "set",
        V::Global(_) => "global",
        V::Obj(_) => "numpy object",
    }
}

fn dtype_of(v: &V) -> Result<Dtype> {
    match v {
        V::Obj(o) => match &*o.borrow() {
            Obj::Dtype {
                name,
                order,
                structured,
            } => {
                let mut d = Dtype::parse(name);
                d.little_endian = *order != '>';
                if *structured {
                    d.kind = '?';
                    d.descr = format!("structured {name}");
                }
                Ok(d)
            }
            _ => bail!("an array where a numpy dtype should be"),
        },
        other => bail!("a {} where a numpy dtype should be", vname(other)),
    }
}

fn decode(dt: &Dtype, b: &[u8]) -> f64 {
    let mut buf = [0u8; 8];
    buf[..b.len()].copy_from_slice(b);
    if !dt.little_endian {
        buf[..b.len()].reverse();
    }
    match (dt.kind, dt.size) {
        ('b', _) => (b[0] != 0) as u8 as f64,
        ('f', 2) => f16_to_f64(u16::from_le_bytes([buf[0], buf[1]])),
        ('f', 4) => f32::from_le_bytes(buf[..4].try_into().unwrap()) as f64,
        ('f', _) => f64::from_le_bytes(buf),
        ('i', 1) => buf[0] as i8 as f64,
        ('i', 2) => i16::from_le_bytes([buf[0], buf[1]]) as f64,
        ('i', 4) => i32::from_le_bytes(buf[..4].try_into().unwrap()) as f64,
        ('i', _) => i64::from_le_bytes(buf) as f64,
        (_, 1) => buf[0] as f64,
        (_, 2) => u16::from_le_bytes([buf[0], buf[1]]) as f64,
        (_, 4) => u32::from_le_bytes(buf[..4].try_into().unwrap()) as f64,
        _ => u64::from_le_bytes(buf) as f64,
    }
}

fn f16_to_f64(h: u16) -> f64 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = ((h >> 10) & 0x1f) as i32;
    let frac = (h & 0x3ff) as f64;
    sign * match exp {
        0 => frac * 2f64.powi(-24),
        31 if frac == 0.0 => f64::INFINITY,
        31 => f64::NAN,
        e => (1.0 + frac / 1024.0) * 2f64.powi(e - 15),
    }
}

fn spend(budget: &mut u64, n: u64) -> Result<()> {
    if *budget < n {
        bail!(
            "the pickle expands to more values than a scene can have (shared or recursive objects)"
        );
    }
    *budget -= n;
    Ok(())
}

fn to_py(v: &V, depth: usize, budget: &mut u64) -> Result<Py> {
    if depth > MAX_DEPTH {
        bail!("objects nested more than {MAX_DEPTH} deep (recursive?)");
    }
    spend(budget, 1)?;
    let seq = |items: &[V], budget: &mut u64| -> Result<Vec<Py>> {
        items.iter().map(|x| to_py(x, depth + 1, budget)).collect()
    };
    Ok(match v {
        V::None => Py::None,
        V::Bool(b) => Py::Bool(*b),
        V::Int(i) => Py::Int(*i),
        V::Float(f) => Py::Float(*f),
        V::Str(s) => {
            spend(budget, s.len() as u64 / 8)?;
            Py::Str(s.to_string())
        }
        V::Bytes(b) => {
            spend(budget, b.len() as u64 / 8)?;
            Py::Bytes(b.to_vec())
        }
        V::Tuple(t) => Py::Tuple(seq(t, budget)?),
        V::List(l) => Py::List(seq(&l.borrow(), budget)?),
        V::Set(l) => Py::Set(seq(&l.borrow(), budget)?),
        V::Dict(d) => {
            let d = d.borrow();
            let mut out = Vec::with_capacity(d.len());
            for (k, x) in d.iter() {
                out.push((to_py(k, depth + 1, budget)?, to_py(x, depth + 1, budget)?));
            }
            Py::Dict(out)
        }
        V::Global(g) => bail!("a bare global ({g:?}) where a value should be"),
        V::Obj(o) => match &*o.borrow() {
            Obj::PendingArray => bail!("a numpy array that was never filled (no BUILD)"),
            Obj::Dtype { .. } => bail!("a bare numpy dtype where a value should be"),
            Obj::Array {
                shape,
                dtype,
                fortran,
                data,
            } => Py::Array(array(shape, dtype, *fortran, data, depth, budget)?),
        },
    })
}

fn array(
    shape: &[usize],
    dtype: &V,
    fortran: bool,
    data: &V,
    depth: usize,
    budget: &mut u64,
) -> Result<NdArray> {
    let dt = dtype_of(dtype)?;
    let n = shape
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or_else(|| anyhow!("ndarray shape {shape:?} overflows"))?;
    let data = match (dt.kind, data) {
        ('?', _) => ArrayData::Unsupported,
        ('O', V::List(items)) => {
            let items = items.borrow();
            if items.len() != n {
                bail!(
                    "object ndarray of shape {shape:?} holds {} items",
                    items.len()
                );
            }
            ArrayData::Obj(
                items
                    .iter()
                    .map(|x| to_py(x, depth + 1, budget))
                    .collect::<Result<_>>()?,
            )
        }
        ('O', other) => bail!("object ndarray with {} data", vname(other)),
        (_, V::Bytes(b)) => {
            let want = n
                .checked_mul(dt.size)
                .ok_or_else(|| anyhow!("ndarray shape {shape:?} overflows"))?;
            if b.len() != want {
                bail!(
                    "ndarray {} {shape:?} needs {want} bytes of data, the pickle has {}",
                    dt.name(),
                    b.len()
                );
            }
            spend(budget, n as u64 / 8)?;
            if dt.kind == 'U' {
                let chars = dt.size / 4;
                let mut out = Vec::with_capacity(n);
                for e in b.chunks_exact(dt.size.max(1)).take(n) {
                    let mut s = String::new();
                    for c in e.chunks_exact(4).take(chars) {
                        let mut w = [c[0], c[1], c[2], c[3]];
                        if !dt.little_endian {
                            w.reverse();
                        }
                        match char::from_u32(u32::from_le_bytes(w)) {
                            Some('\0') => break,
                            Some(ch) => s.push(ch),
                            None => bail!("ndarray of strings holds an invalid character"),
                        }
                    }
                    out.push(s);
                }
                ArrayData::Str(out)
            } else {
                ArrayData::Num(b.chunks_exact(dt.size).map(|e| decode(&dt, e)).collect())
            }
        }
        (_, other) => bail!("ndarray {} with {} data", dt.name(), vname(other)),
    };
    let data = if fortran && shape.len() > 1 {
        to_c_order(shape, data)
    } else {
        data
    };
    Ok(NdArray {
        shape: shape.to_vec(),
        dtype: dt,
        data,
    })
}

/// Reorders Fortran-ordered (column-major) elements into C order.
fn to_c_order(shape: &[usize], data: ArrayData) -> ArrayData {
    fn reorder<T: Clone>(shape: &[usize], v: Vec<T>) -> Vec<T> {
        let n = v.len();
        let mut out = Vec::with_capacity(n);
        let mut idx = vec![0usize; shape.len()];
        for _ in 0..n {
            // Fortran offset of the C-order index `idx`.
            let mut off = 0;
            let mut stride = 1;
            for (d, &i) in idx.iter().enumerate() {
                off += i * stride;
                stride *= shape[d];
            }
            out.push(v[off].clone());
            for d in (0..shape.len()).rev() {
                idx[d] += 1;
                if idx[d] < shape[d] {
                    break;
                }
                idx[d] = 0;
            }
        }
        out
    }
    match data {
        ArrayData::Num(v) => ArrayData::Num(reorder(shape, v)),
        ArrayData::Str(v) => ArrayData::Str(reorder(shape, v)),
        ArrayData::Obj(v) => ArrayData::Obj(reorder(shape, v)),
        ArrayData::Unsupported => ArrayData::Unsupported,
    }
}
