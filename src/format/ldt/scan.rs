//! Byte-level scanning for EULUMDAT: lines, whitespace-separated tokens and
//! the number syntax, all with 1-based line numbers and no allocation.
//!
//! EULUMDAT numbers are ASCII; text fields may be UTF-8 or Latin-1/CP1252
//! and are decoded by [`lex::decode_text`](crate::format::lex::decode_text),
//! the one decoder both formats share. The number syntax ([`parse_number`]) accepts
//!
//! ```text
//! [+-] digits [(. | ,) digits] [(e | E) [+-] digits]      (at least one digit)
//! ```
//!
//! where `digits` may contain `_` (ignored) and the decimal separator may be a
//! comma (`0,5` = 0.5) — EULUMDAT has no thousands separators and never uses a
//! comma between numbers. Plain decimals (`123.4`) take a fast path; everything
//! else goes through a nom grammar and, when the fast path cannot be exact,
//! `str::parse::<f64>` on a stack copy.

use nom::{
    IResult, Parser,
    bytes::complete::take_while,
    character::complete::{digit1, one_of},
    combinator::opt,
    sequence::preceded,
};

/// The UTF-8 byte order mark.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// A line of the input: its 1-based number and content without line ending.
#[derive(Debug, Clone, Copy)]
pub(super) struct Line<'a> {
    /// 1-based line number.
    pub(super) number: u32,
    /// Content without the line terminator (and without trailing CRs).
    pub(super) text: &'a [u8],
    /// The input from the start of this line to its end: `text` and what
    /// follows, so that a number scanner may read a word at a time past
    /// the end of a short line.
    pub(super) rest: &'a [u8],
}

/// A cursor over the lines of a file.
///
/// Lines end at LF; trailing CRs are dropped, so CRLF and stray CRs before
/// the LF are both fine. A file with no LF at all but with CRs (classic Mac)
/// is split at CR instead. A leading UTF-8 BOM is skipped.
#[derive(Debug, Clone)]
pub(super) struct Lines<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: u32,
    newline: u8,
}

impl<'a> Lines<'a> {
    /// Starts at the first line, after a BOM if there is one.
    pub(super) fn new(bytes: &'a [u8]) -> Self {
        let bytes = bytes.strip_prefix(BOM).unwrap_or(bytes);
        let newline = if !bytes.contains(&b'\n') && bytes.contains(&b'\r') {
            b'\r'
        } else {
            b'\n'
        };
        Lines {
            bytes,
            pos: 0,
            line: 1,
            newline,
        }
    }

    /// The next line, or `None` at the end of the input.
    pub(super) fn next_line(&mut self) -> Option<Line<'a>> {
        if self.pos >= self.bytes.len() {
            return None;
        }
        let rest = &self.bytes[self.pos..];
        let (mut text, advance) = match rest.iter().position(|&b| b == self.newline) {
            Some(i) => (&rest[..i], i + 1),
            None => (rest, rest.len()),
        };
        while let [head @ .., b'\r'] = text {
            text = head;
        }
        let line = Line {
            number: self.line,
            text,
            rest,
        };
        self.pos += advance;
        self.line = self.line.saturating_add(1);
        Some(line)
    }

    /// The number the next line will have.
    pub(super) fn line_number(&self) -> u32 {
        self.line
    }

    /// How many lines are left (a final line without terminator counts),
    /// counting no further than `limit`: the cost is that of `limit` lines,
    /// not of the file.
    pub(super) fn remaining_lines_up_to(&self, limit: usize) -> usize {
        let mut rest = &self.bytes[self.pos..];
        let mut n = 0;
        while n < limit && !rest.is_empty() {
            n += 1;
            rest = match rest.iter().position(|&b| b == self.newline) {
                Some(i) => &rest[i + 1..],
                None => &[],
            };
        }
        n
    }

    /// Turns the rest of the input into a token stream.
    pub(super) fn into_tokens(self) -> Tokens<'a> {
        Tokens {
            bytes: self.bytes,
            pos: self.pos,
            line: self.line,
            line_start: self.pos,
            newline: self.newline,
        }
    }
}

/// A whitespace-separated token with its position.
#[derive(Debug, Clone, Copy)]
pub(super) struct Token<'a> {
    /// The bytes of the token (never empty, no whitespace).
    pub(super) text: &'a [u8],
    /// 1-based line number.
    pub(super) line: u32,
    /// 1-based byte column.
    pub(super) column: u32,
}

/// Whitespace-separated tokens across lines (angle and intensity blocks).
#[derive(Debug, Clone)]
pub(super) struct Tokens<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: u32,
    line_start: usize,
    newline: u8,
}

impl<'a> Tokens<'a> {
    /// Bytes not yet consumed.
    pub(super) fn remaining_bytes(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// The line the cursor is on (the last line once the input is used up).
    pub(super) fn line(&self) -> u32 {
        self.line
    }

    /// Moves past whitespace, counting lines; false at the end of the input.
    #[inline]
    fn skip_space(&mut self) -> bool {
        let bytes = self.bytes;
        let mut pos = self.pos;
        while pos < bytes.len() {
            let b = bytes[pos];
            if b == self.newline {
                self.line = self.line.saturating_add(1);
                self.line_start = pos + 1;
            } else if !is_space(b) {
                self.pos = pos;
                return true;
            }
            pos += 1;
        }
        self.pos = pos;
        false
    }

    /// The token starting at the cursor (which is on a non-space byte).
    #[inline]
    fn take_token(&mut self) -> Token<'a> {
        let bytes = self.bytes;
        let start = self.pos;
        let mut pos = start;
        while pos < bytes.len() && !is_space(bytes[pos]) {
            pos += 1;
        }
        self.pos = pos;
        Token {
            text: &bytes[start..pos],
            line: self.line,
            column: u32::try_from(start - self.line_start + 1).unwrap_or(u32::MAX),
        }
    }

    /// The next token, or `None` when only whitespace is left.
    #[inline]
    pub(super) fn next_token(&mut self) -> Option<Token<'a>> {
        self.skip_space().then(|| self.take_token())
    }

    /// The next token read as a number: `Ok` with the value when it is a
    /// plain decimal (tokenized and converted in one pass), else `Err` with
    /// the token for [`parse_number`] and error reporting. `None` at the end.
    ///
    /// What [`fill_plain_numbers`](Self::fill_plain_numbers) does value by
    /// value, kept as its oracle in the tests.
    #[cfg(test)]
    pub(super) fn next_plain_number(&mut self) -> Option<Result<f64, Token<'a>>> {
        self.skip_space().then(|| self.plain_number_here())
    }

    /// Reads plain decimals into `out`, from its front, as repeated
    /// [`next_plain_number`](Self::next_plain_number) calls would, and returns
    /// how many it read: with the token that stopped it (taken, for the
    /// general parser), or `None` when `out` is full or the input ended.
    ///
    /// The intensity loop: the cursor is a local, written back once, so it
    /// stays in a register (through `&mut self` every blank's step was a
    /// store), and the lines are counted then, over the bytes passed. The
    /// cursor may stand past the blank after the last value.
    pub(super) fn fill_plain_numbers(&mut self, out: &mut [f64]) -> (usize, Option<Token<'a>>) {
        let bytes = self.bytes;
        let mut pos = self.pos;
        let mut read = out.len();
        for (k, slot) in out.iter_mut().enumerate() {
            while pos < bytes.len() && is_space(bytes[pos]) {
                pos += 1;
            }
            if pos == bytes.len() {
                read = k;
                break;
            }
            let rest = &bytes[pos..];
            if let Some((value, len)) = crate::format::lex::decimal_prefix(rest) {
                match rest.get(len) {
                    // The blank after the value is taken with it.
                    Some(&b) if is_space(b) => {
                        pos += len + 1;
                        *slot = value;
                        continue;
                    }
                    None => {
                        pos += len;
                        *slot = value;
                        continue;
                    }
                    Some(_) => {}
                }
            }
            self.count_lines_to(pos);
            return (k, Some(self.take_token()));
        }
        self.count_lines_to(pos);
        (read, None)
    }

    /// Moves the cursor forward to `to`, counting the line breaks on the way
    /// ([`lex::line_breaks`](crate::format::lex::line_breaks), instead of a
    /// test a blank).
    fn count_lines_to(&mut self, to: usize) {
        let span = &self.bytes[self.pos..to];
        if let Some((breaks, last)) = crate::format::lex::line_breaks(span, self.newline) {
            self.line = self.line.saturating_add(breaks);
            self.line_start = self.pos + last + 1;
        }
        self.pos = to;
    }

    /// [`next_plain_number`](Self::next_plain_number) with the 1-based line
    /// and column where the token starts, for errors about its value.
    #[inline]
    pub(super) fn next_plain_number_at(&mut self) -> Option<(Result<f64, Token<'a>>, u32, u32)> {
        if !self.skip_space() {
            return None;
        }
        let (line, column) = (
            self.line,
            u32::try_from(self.pos - self.line_start + 1).unwrap_or(u32::MAX),
        );
        Some((self.plain_number_here(), line, column))
    }

    /// The token at the cursor (on a non-space byte) as a plain decimal, or
    /// the token itself when it is anything else.
    #[inline(always)]
    fn plain_number_here(&mut self) -> Result<f64, Token<'a>> {
        // Tokenized and converted in one pass by the shared plain-decimal
        // scanner (which reads the rest of the input a word at a time, so
        // short tokens take its fast path too); a comma does not end an
        // EULUMDAT number (it may be a decimal comma), so only a blank or
        // the end does.
        let rest = &self.bytes[self.pos..];
        if let Some((value, len)) = crate::format::lex::decimal_prefix(rest) {
            if rest.get(len).is_none_or(|&b| is_space(b)) {
                self.pos += len;
                return Ok(value);
            }
        }
        Err(self.take_token())
    }
}

/// ASCII whitespace as EULUMDAT writers use it (space, tab, CR, LF, VT, FF).
#[inline]
fn is_space(b: u8) -> bool {
    SPACES[usize::from(b)]
}

/// [`is_space`] of every byte: one load instead of a chain of compares in
/// the intensity loop, where it is asked twice a value.
static SPACES: [bool; 256] = crate::format::lex::byte_set(b" \t\r\n\x0b\x0c");

/// Why a token is not a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum NumberError {
    /// Not the number syntax at all.
    Syntax,
    /// NaN, an infinity, or a value too large for f64.
    NotFinite,
}

/// Exact powers of ten representable in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Largest mantissa that converts to f64 exactly (2⁵³).
const MAX_EXACT_MANTISSA: u64 = 1 << 53;

/// `mantissa × 10^exp10`, correctly rounded, when that is possible with one
/// IEEE operation (Clinger's fast path); `None` otherwise.
#[inline]
fn fast_value(mantissa: u64, exp10: i32) -> Option<f64> {
    if mantissa > MAX_EXACT_MANTISSA {
        return None;
    }
    let m = mantissa as f64;
    match exp10 {
        0 => Some(m),
        1..=22 => Some(m * POW10[exp10 as usize]),
        -22..=-1 => Some(m / POW10[(-exp10) as usize]),
        _ => None,
    }
}

/// Parses one number (see the module docs for the syntax).
///
/// Does not allocate unless the token is longer than 64 bytes and needs the
/// slow path.
#[inline]
pub(super) fn parse_number(token: &[u8]) -> Result<f64, NumberError> {
    if let Some(v) = parse_plain(token) {
        return Ok(v);
    }
    parse_general(token)
}

/// Fast path: a whole token that is a plain decimal (see
/// [`lex::decimal_prefix`](crate::format::lex::decimal_prefix)).
#[inline]
fn parse_plain(token: &[u8]) -> Option<f64> {
    match crate::format::lex::decimal_prefix(token) {
        Some((value, len)) if len == token.len() => Some(value),
        _ => None,
    }
}

/// The parts of a number as the grammar splits them.
struct Parts<'a> {
    negative: bool,
    int: &'a [u8],
    frac: &'a [u8],
    exp: Option<(bool, &'a [u8])>,
}

fn digits(i: &[u8]) -> IResult<&[u8], &[u8]> {
    take_while(|c: u8| c.is_ascii_digit() || c == b'_')(i)
}

fn sign(i: &[u8]) -> IResult<&[u8], bool> {
    opt(one_of("+-")).map(|s| s == Some('-')).parse(i)
}

/// The number grammar of the module docs, in nom.
fn number_parts(i: &[u8]) -> IResult<&[u8], Parts<'_>> {
    (
        sign,
        digits,
        opt(preceded(one_of(".,"), digits)),
        opt(preceded(one_of("eE"), (sign, digit1))),
    )
        .map(|(negative, int, frac, exp)| Parts {
            negative,
            int,
            frac: frac.unwrap_or(&[]),
            exp,
        })
        .parse(i)
}

#[cold]
fn parse_general(token: &[u8]) -> Result<f64, NumberError> {
    let parts = match number_parts(token) {
        Ok((&[], parts)) => parts,
        _ => return Err(non_number(token)),
    };
    let is_digit = |c: &&u8| c.is_ascii_digit();
    if parts.int.iter().chain(parts.frac).filter(is_digit).count() == 0 {
        return Err(NumberError::Syntax);
    }
    // Try the exact fast path on the digits.
    let mut mantissa: u64 = 0;
    let mut significant = 0u32;
    let mut frac_digits: i64 = 0;
    let mut overflow = false;
    for (i, &b) in parts.int.iter().chain(parts.frac).enumerate() {
        if !b.is_ascii_digit() {
            continue;
        }
        if significant >= 19 {
            overflow = true;
            break;
        }
        mantissa = mantissa * 10 + u64::from(b - b'0');
        if mantissa != 0 {
            significant += 1;
        }
        if i >= parts.int.len() {
            frac_digits += 1;
        }
    }
    let exp: i64 = match parts.exp {
        None => 0,
        Some((neg, d)) => {
            // More than 6 exponent digits is beyond any f64; the slow path
            // turns it into 0 or infinity.
            let e = if d.len() > 6 {
                overflow = true;
                0
            } else {
                d.iter().fold(0i64, |a, &c| a * 10 + i64::from(c - b'0'))
            };
            if neg { -e } else { e }
        }
    };
    if !overflow {
        let e10 = exp - frac_digits;
        if let Ok(e10) = i32::try_from(e10) {
            if let Some(v) = fast_value(mantissa, e10) {
                return Ok(if parts.negative { -v } else { v });
            }
        }
    }
    slow_parse(&parts)
}

/// Rebuilds the number without `_` and with a `.` and lets the standard
/// library round it.
fn slow_parse(parts: &Parts<'_>) -> Result<f64, NumberError> {
    let mut buf = [0u8; 64];
    let mut heap = Vec::new();
    let mut len = 0usize;
    let mut push = |b: u8| {
        if len < buf.len() {
            buf[len] = b;
        } else {
            if heap.is_empty() {
                heap.extend_from_slice(&buf);
            }
            heap.push(b);
        }
        len += 1;
    };
    if parts.negative {
        push(b'-');
    }
    parts
        .int
        .iter()
        .filter(|c| **c != b'_')
        .for_each(|&c| push(c));
    push(b'.');
    parts
        .frac
        .iter()
        .filter(|c| **c != b'_')
        .for_each(|&c| push(c));
    if let Some((neg, d)) = parts.exp {
        push(b'e');
        if neg {
            push(b'-');
        }
        d.iter().for_each(|&c| push(c));
    }
    let text = if heap.is_empty() {
        &buf[..len]
    } else {
        &heap[..]
    };
    // The grammar admits only ASCII, so this cannot fail; treat it as a
    // syntax error rather than panic.
    let s = std::str::from_utf8(text).map_err(|_| NumberError::Syntax)?;
    let v: f64 = s.parse().map_err(|_| NumberError::Syntax)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(NumberError::NotFinite)
    }
}

/// Tells NaN and infinity spellings apart from other non-numbers.
fn non_number(token: &[u8]) -> NumberError {
    let body = match token {
        [b'+' | b'-', rest @ ..] => rest,
        _ => token,
    };
    let named = |name: &[u8]| body.eq_ignore_ascii_case(name);
    if named(b"nan") || named(b"inf") || named(b"infinity") {
        NumberError::NotFinite
    } else {
        NumberError::Syntax
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spaces_are_ascii_whitespace() {
        for b in 0..=255u8 {
            let want = matches!(b, b' ' | b'\t' | b'\r' | b'\n' | 0x0b | 0x0c);
            assert_eq!(is_space(b), want, "{b:#04x}");
        }
    }

    fn num(s: &str) -> Result<f64, NumberError> {
        parse_number(s.as_bytes())
    }

    #[test]
    fn plain_and_general_numbers() {
        assert_eq!(num("123.4"), Ok(123.4));
        assert_eq!(num("-0.5"), Ok(-0.5));
        assert_eq!(num("37.0"), Ok(37.0));
        assert_eq!(num(".5"), Ok(0.5));
        assert_eq!(num("5."), Ok(5.0));
        assert_eq!(num("+5"), Ok(5.0));
        assert_eq!(num("0,5"), Ok(0.5));
        assert_eq!(num("1_000"), Ok(1000.0));
        assert_eq!(num("1.5e3"), Ok(1500.0));
        assert_eq!(num("1E-2"), Ok(0.01));
        assert_eq!(
            num("12345678901234567890123"),
            Ok(12345678901234567890123.0)
        );
        assert_eq!(num("1e-320"), Ok(1e-320));
        assert_eq!(num("0.1000000000000000055511151231257827"), Ok(0.1));
    }

    #[test]
    fn refusals() {
        for bad in [
            "", "-", ".", "-.", "1.2.3", "1,000.5", "abc", "1e", "e5", "12a", "_",
        ] {
            assert_eq!(num(bad), Err(NumberError::Syntax), "{bad:?}");
        }
        for bad in ["nan", "NaN", "-inf", "Infinity", "1e999", "-1e400"] {
            assert_eq!(num(bad), Err(NumberError::NotFinite), "{bad:?}");
        }
    }

    #[test]
    fn shortest_form_round_trips() {
        for v in [
            0.1,
            1.0 / 3.0,
            123456.789,
            1e-7,
            5e-324,
            f64::MAX,
            2.5e15,
            9007199254740993.0,
        ] {
            assert_eq!(num(&format!("{v}")), Ok(v), "{v}");
            assert_eq!(num(&format!("{}", -v)), Ok(-v), "{v}");
        }
    }

    #[test]
    fn lines_handle_bom_crlf_and_cr() {
        let mut l = Lines::new(b"\xEF\xBB\xBFa\r\nb\r\r\nc");
        let texts: Vec<_> =
            std::iter::from_fn(|| l.next_line().map(|x| (x.number, x.text))).collect();
        assert_eq!(texts, vec![(1, &b"a"[..]), (2, b"b"), (3, b"c")]);
        let mut mac = Lines::new(b"a\rb\r");
        assert_eq!(mac.next_line().unwrap().text, b"a");
        assert_eq!(mac.remaining_lines_up_to(5), 1);
        assert_eq!(Lines::new(b"a\nb\nc").remaining_lines_up_to(2), 2);
        assert_eq!(mac.next_line().unwrap().text, b"b");
        assert!(mac.next_line().is_none());
    }

    #[test]
    fn one_pass_numbers_agree_with_parse_number() {
        let tokens = [
            "0",
            "207.00",
            "-1.5",
            "5.",
            ".25",
            "00012.5000",
            "1234567890123456789",
            "12345678901234567890",
            "0.1234567890123456789012",
            "9007199254740993",
            "1e3",
            "0,5",
            "-",
            ".",
            "1.2.3",
            "12x",
            "nan",
        ];
        let text = tokens.join("\r\n");
        let mut t = Lines::new(text.as_bytes()).into_tokens();
        for want in tokens {
            let got = match t.next_plain_number().unwrap() {
                Ok(v) => Ok(v),
                Err(token) => {
                    assert_eq!(token.text, want.as_bytes());
                    parse_number(token.text)
                }
            };
            assert_eq!(got, num(want), "{want}");
        }
        assert!(t.next_plain_number().is_none());
    }

    proptest::proptest! {
        #[test]
        fn fill_plain_numbers_matches_next_plain_number(
            text in proptest::collection::vec(
                proptest::prop_oneof![
                    4 => proptest::sample::select(b"0123456789. ,\n\r\t".to_vec()),
                    1 => proptest::prelude::any::<u8>(),
                ], 0..60),
            want in 0usize..12,
        ) {
            // `want` values by the fill against one call at a time: the same
            // values, the same stopping token, the same next token after.
            let mut filled = Lines::new(&text).into_tokens();
            let mut stepped = filled.clone();
            let mut out = vec![f64::NAN; want];
            let (read, stop) = filled.fill_plain_numbers(&mut out);
            let mut values = Vec::new();
            let mut expected_stop = None;
            while values.len() < want {
                match stepped.next_plain_number() {
                    Some(Ok(v)) => values.push(v),
                    Some(Err(token)) => { expected_stop = Some(token); break; }
                    None => break,
                }
            }
            proptest::prop_assert_eq!(read, values.len());
            proptest::prop_assert_eq!(
                out[..read].iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                values.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
            );
            let key = |t: Option<Token<'_>>| t.map(|t| (t.text.to_vec(), t.line, t.column));
            proptest::prop_assert_eq!(key(stop), key(expected_stop));
            // Before the same next token (the fill may have taken the blank
            // after its last value).
            filled.skip_space();
            stepped.skip_space();
            proptest::prop_assert_eq!(
                (filled.pos, filled.line, filled.line_start),
                (stepped.pos, stepped.line, stepped.line_start)
            );
        }
    }

    #[test]
    fn tokens_keep_positions() {
        let mut l = Lines::new(b"head\n 1 2\n\n  3\n");
        l.next_line();
        let mut t = l.into_tokens();
        let got: Vec<_> =
            std::iter::from_fn(|| t.next_token().map(|k| (k.text, k.line, k.column))).collect();
        assert_eq!(got, vec![(&b"1"[..], 2, 2), (b"2", 2, 4), (b"3", 4, 3)]);
    }
}
