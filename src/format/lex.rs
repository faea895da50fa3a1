//! Byte-level scanning shared by the readers: numbers with positions, lines,
//! and text decoding.
//!
//! Numbers are ASCII; text fields may be UTF-8, Latin-1 or CP1252 (or, in real
//! files, Shift-JIS), so text is decoded as UTF-8 when it is valid and byte by
//! byte otherwise — never refused. Token scanning uses nom combinators over
//! `&[u8]`; the number itself goes through [`parse_f64`], which has an exact
//! fast path for plain decimals (`123.45`) and falls back to the standard
//! library for everything else.

use nom::IResult;
use nom::Parser;
use nom::bytes::complete::take_while1;

use crate::error::{ParseError, ParseErrorKind};

/// Powers of ten that are exact in f64 (10⁰ … 10²²).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Parses an ASCII number token, exactly as `str::parse::<f64>` would.
///
/// Plain decimals with at most 15 significant digits and 22 fraction digits take
/// a fast path: the digits form an integer m < 2⁵³ and the result is m / 10ᵏ,
/// one correctly rounded division of two exact values, hence the same double
/// the standard parser returns (Clinger's fast path). With 16 to 19 digits
/// (the shortest round-trip text of most doubles) the quotient is taken in
/// 128-bit integers and rounded exactly. Anything else (exponents, longer
/// mantissas, `inf`, `nan`) goes to the standard parser. Returns `None` for
/// a token that is not a number; non-finite results are returned and left for
/// the caller to refuse.
#[must_use]
pub fn parse_f64(token: &[u8]) -> Option<f64> {
    if let (Some(value), len) = plain_decimal(token) {
        if len == token.len() {
            return Some(value);
        }
    }
    std::str::from_utf8(token).ok()?.parse::<f64>().ok()
}

/// Clinger's fast path over the plain decimal (`[+-]digits[.digits]`) at the
/// start of `bytes` (and [`long_decimal`] past 15 digits): returns its value
/// when it has at most 19 significant digits and 22 fraction digits, and the
/// index where scanning stopped (the first byte that is not part of a plain
/// decimal, or the first byte past the 2nd dot). The value is only
/// meaningful for the caller when that index ends the token.
#[inline(always)]
fn plain_decimal(bytes: &[u8]) -> (Option<f64>, usize) {
    let (negative, start) = match bytes.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let mut mantissa: u64 = 0;
    let mut n_digits = 0usize;
    let mut any_digit = false;
    let mut dot: Option<usize> = None;
    let mut i = start;
    while let Some(&b) = bytes.get(i) {
        let d = b.wrapping_sub(b'0');
        if d < 10 {
            mantissa = mantissa.wrapping_mul(10).wrapping_add(u64::from(d));
            n_digits += usize::from(mantissa != 0);
            any_digit = true;
        } else if b == b'.' && dot.is_none() {
            dot = Some(i);
        } else {
            break;
        }
        i += 1;
    }
    let frac_digits = dot.map_or(0, |d| i - d - 1);
    if !any_digit || frac_digits >= POW10.len() {
        return (None, i);
    }
    // Up to 19 digits the mantissa is exact in a u64 (< 10¹⁹).
    if n_digits > 19 {
        return (None, i);
    }
    let value = decimal_value(mantissa, frac_digits);
    (Some(if negative { -value } else { value }), i)
}

/// `mantissa / 10^frac_digits`, correctly rounded, for an exact mantissa
/// (below 10¹⁹) and at most 22 fraction digits: Clinger's fast path (one
/// division of two exact doubles) when the mantissa is at most 2⁵³,
/// [`long_decimal`] above.
#[inline(always)]
fn decimal_value(mantissa: u64, frac_digits: usize) -> f64 {
    if mantissa <= 1 << 53 {
        // An integer needs no division (by 1: the same value).
        if frac_digits == 0 {
            mantissa as f64
        } else {
            mantissa as f64 / POW10[frac_digits]
        }
    } else {
        long_decimal(mantissa, frac_digits)
    }
}

/// `mantissa / 10^frac_digits`, correctly rounded (ties to even), for the
/// mantissas above 2⁵³ (16 to 19 digits) that Clinger's fast path cannot
/// take: what shortest round-trip writers (Python, JavaScript) put in many
/// values.
///
/// 10ᵏ = 2ᵏ·5ᵏ, so the quotient is `n / 5ᵏ` scaled by a power of two, with
/// `n = mantissa · 2ˢ` shifted to fill 128 bits. For k ≤ 22, 5ᵏ < 2⁵², so
/// the integer quotient q keeps at least 76 bits; its top 53 are the
/// significand, and the bits below with the remainder (which only breaks
/// ties) decide the rounding exactly. The mantissa is above 2⁵³, so the
/// result is above 10⁻⁷: always a normal number.
#[inline(never)]
fn long_decimal(mantissa: u64, frac_digits: usize) -> f64 {
    debug_assert!(mantissa > 1 << 53 && frac_digits < POW10.len());
    let shift = 64 + mantissa.leading_zeros();
    let n = u128::from(mantissa) << shift;
    let five = u128::from(5u64.pow(frac_digits as u32));
    let (q, r) = (n / five, n % five);
    let drop = 128 - q.leading_zeros() - 53;
    let mut significand = (q >> drop) as u64;
    let below = q & ((1u128 << drop) - 1);
    let half = 1u128 << (drop - 1);
    if below > half || (below == half && (r != 0 || significand & 1 == 1)) {
        significand += 1;
    }
    // The value is significand · 2^(drop − shift − k); a carry to 2⁵³ only
    // moves the binary point.
    let mut exponent = i64::from(drop) - i64::from(shift) - frac_digits as i64;
    if significand == 1 << 53 {
        significand >>= 1;
        exponent += 1;
    }
    let biased = (exponent + 52 + 1023) as u64;
    f64::from_bits((biased << 52) | (significand & ((1 << 52) - 1)))
}

/// The plain decimal (`[+-]digits[.digits]`, at most 19 significant and 22
/// fraction digits) at the start of `bytes`, converted exactly, and the
/// number of bytes it spans; `None` when the start is not one. The caller
/// decides whether what follows ends the token (a separator for IES, a blank
/// for EULUMDAT, where a comma is a decimal comma).
#[inline(always)]
pub(crate) fn decimal_prefix(bytes: &[u8]) -> Option<(f64, usize)> {
    if let Some(found) = swar_decimal(bytes) {
        return Some(found);
    }
    match plain_decimal(bytes) {
        (Some(value), len) => Some((value, len)),
        (None, _) => None,
    }
}

/// The 8 bytes at `at` as a little-endian word (first byte lowest), or
/// `None` when fewer remain.
#[inline(always)]
fn load8(bytes: &[u8], at: usize) -> Option<u64> {
    let chunk: [u8; 8] = bytes.get(at..at.checked_add(8)?)?.try_into().ok()?;
    Some(u64::from_le_bytes(chunk))
}

/// How many of the 8 bytes in `word`, from the first, are ASCII digits.
///
/// A byte is flagged non-digit when `b + 0x46` (≥ 0x3A) or `b - 0x30`
/// (< 0x30, or ≥ 0x80) sets its top bit. Carries and borrows only cross out
/// of bytes that are already flagged, so the first flag is exact.
#[inline(always)]
fn leading_digits(word: u64) -> usize {
    const HIGH: u64 = 0x8080_8080_8080_8080;
    let above = word.wrapping_add(0x4646_4646_4646_4646);
    let below = word.wrapping_sub(0x3030_3030_3030_3030);
    ((above | below) & HIGH).trailing_zeros() as usize / 8
}

/// The value of the first `k` (≤ 8) ASCII digits of `word`, by the
/// eight-digit SWAR reduction (pairs, then quads, then the whole).
#[inline(always)]
fn digits_value(word: u64, k: usize) -> u64 {
    if k == 0 {
        return 0;
    }
    // Digit values, shifted so the k digits fill the top bytes and zeros
    // (leading zeros of the number) the bottom ones.
    let v = word.wrapping_sub(0x3030_3030_3030_3030) << (8 * (8 - k));
    let v = v.wrapping_mul(10).wrapping_add(v >> 8);
    let lo = (v & 0x0000_00ff_0000_00ff).wrapping_mul(100 + (1_000_000 << 32));
    let hi = ((v >> 16) & 0x0000_00ff_0000_00ff).wrapping_mul(1 + (10_000 << 32));
    lo.wrapping_add(hi) >> 32
}

/// Powers of ten as integers, for joining the integer and fraction digits.
const POW10_U64: [u64; 8] = [1, 10, 100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000];

/// A word-at-a-time [`plain_decimal`] for the common case: at most 7 integer
/// and 15 fraction digits, 19 in all, with at least 8 bytes after each
/// word's start. Returns the value and the index where it ends, or `None` to
/// let the byte-wise path decide. At most 19 digits, so the mantissa is
/// exact and [`decimal_value`] rounds it correctly.
#[inline(always)]
fn swar_decimal(bytes: &[u8]) -> Option<(f64, usize)> {
    let (negative, start) = match bytes.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let int_word = load8(bytes, start)?;
    let int_digits = leading_digits(int_word);
    if int_digits == 8 {
        return None;
    }
    // Most values (`1234.5`) fit in this one word: close the gap the dot
    // leaves, so the digits on both sides are read as one run.
    if (int_word >> (8 * int_digits)) as u8 == b'.' {
        let low = (1u64 << (8 * int_digits)) - 1;
        let joined = (int_word & low) | ((int_word >> 8) & !low);
        // The top byte of `joined` is 0, so at most 7 digits; 7 means the
        // fraction may go on past this word.
        let digits = leading_digits(joined);
        if digits < 7 {
            if digits == 0 {
                return None;
            }
            let value = digits_value(joined, digits) as f64 / POW10[digits - int_digits];
            return Some((if negative { -value } else { value }, start + digits + 1));
        }
    }
    let mut mantissa = digits_value(int_word, int_digits);
    let mut end = start + int_digits;
    let mut frac_digits = 0;
    if bytes[end] == b'.' {
        let frac_word = load8(bytes, end + 1)?;
        frac_digits = leading_digits(frac_word);
        if frac_digits == 8 {
            // A long fraction (`1248.38678157`, as some exporters write
            // every value, or the 17 digits of `19.60136576983576`): the
            // next word too, while the digits number at most 19 (so
            // m < 10¹⁹ is exact).
            let more_word = load8(bytes, end + 9)?;
            let more = leading_digits(more_word);
            if more == 8 || int_digits + 8 + more > 19 {
                return None;
            }
            mantissa = (mantissa * 100_000_000 + digits_value(frac_word, 8)) * POW10_U64[more]
                + digits_value(more_word, more);
            frac_digits = 8 + more;
        } else {
            mantissa = mantissa * POW10_U64[frac_digits] + digits_value(frac_word, frac_digits);
        }
        end += 1 + frac_digits;
    }
    if int_digits + frac_digits == 0 {
        return None;
    }
    let value = decimal_value(mantissa, frac_digits);
    Some((if negative { -value } else { value }, end))
}

/// Significant decimal digits kept in the values a conversion derives
/// (table values times scales, unit changes, sums of header numbers): 10.
///
/// Products of decimals carry binary noise (`420.59999999999997`,
/// `8100.800000000001`) that other tools print and some refuse; rounded to
/// 10 significant digits they are written `420.6` and `8100.8`. A value moves
/// by at most 5·10⁻¹⁰ of itself, so the flux and every candela stay far
/// within 0.01 %; re-reading the written file gives these rounded values
/// exactly. Values read from a file and written back in the same format are
/// never rounded: they round-trip exactly.
pub const DERIVED_SIGNIFICANT_DIGITS: usize = 10;

/// `v` rounded to [`DERIVED_SIGNIFICANT_DIGITS`] significant decimal digits
/// (the nearest double to that decimal). Zero, non-finite values and values
/// whose rounding would overflow are returned as they are.
#[must_use]
pub fn round_derived(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let text = format!("{:.*e}", DERIVED_SIGNIFICANT_DIGITS - 1, v);
    match text.parse::<f64>() {
        Ok(r) if r.is_finite() => r,
        _ => v,
    }
}

/// Values per line when a writer wraps a list of numbers.
pub const VALUES_PER_LINE: usize = 10;

/// Appends numbers separated by spaces, [`VALUES_PER_LINE`] to a line, each
/// line ended by `eol` (an empty list writes one empty line).
pub fn push_wrapped(out: &mut String, values: &[f64], eol: &str) {
    for chunk in values.chunks(VALUES_PER_LINE) {
        for (j, v) in chunk.iter().enumerate() {
            if j > 0 {
                out.push(' ');
            }
            push_f64(out, *v);
        }
        out.push_str(eol);
    }
    if values.is_empty() {
        out.push_str(eol);
    }
}

/// Decimals the fast path of [`push_f64`] tries (10¹⁵ is exact, as is every
/// integer below 10¹⁵).
const MAX_FAST_DECIMALS: usize = 15;

/// Appends `v` in a form that parses back to exactly `v`.
///
/// Numbers with at most 15 decimals and fewer than 16 significant digits —
/// every value in a photometric file, and the 10-digit values a conversion
/// derives — take a fast path: the smallest k with m = round(v·10ᵏ) and
/// m / 10ᵏ == v (m and 10ᵏ are exact and the division is correctly
/// rounded, so the decimal m·10⁻ᵏ reads back as v) is printed as an integer
/// with a decimal point, without the formatting machinery. The fewest
/// decimals at this magnitude are the fewest significant digits, and m is
/// the nearest at that count, so this is the text `{}` (Rust's shortest
/// round-trip form) gives, which everything else uses. Either way no
/// trailing zeros and no float noise.
pub fn push_f64(out: &mut String, v: f64) {
    if v.is_finite() && v.abs() < 1e11 {
        for (k, &p) in POW10[..=MAX_FAST_DECIMALS].iter().enumerate() {
            let m = (v * p).round();
            if m.abs() >= 1e15 {
                break;
            }
            if m / p == v {
                push_scaled(out, m, k);
                return;
            }
        }
    }
    use std::fmt::Write as _;
    let _ = write!(out, "{v}");
}

/// "00", "01", … "99": two digits per table read when printing integers.
const DIGIT_PAIRS: &[u8; 200] = b"\
0001020304050607080910111213141516171819\
2021222324252627282930313233343536373839\
4041424344454647484950515253545556575859\
6061626364656667686970717273747576777879\
8081828384858687888990919293949596979899";

/// Appends the integer `m` (|m| < 10¹⁵) with a decimal point `k` digits from
/// the right, e.g. (12345, 2) → `123.45`, (5, 2) → `0.05`, (-0, 0) → `0`.
///
/// The digits are formed right to left in a stack buffer, two per division
/// by 100, and appended with one `push_str`.
fn push_scaled(out: &mut String, m: f64, k: usize) {
    let mut n = m.abs() as u64;
    let negative = m < 0.0 && n != 0;
    // 15 digits, a point, a leading zero, a sign: 18 bytes at most.
    let mut buf = [0u8; 24];
    let mut pos = buf.len();
    // At least k + 1 digits, so that 5 with k = 2 is 0.05.
    let mut digits = 0;
    while n >= 100 || digits + 2 <= k {
        let d = (n % 100) as usize * 2;
        n /= 100;
        pos -= 2;
        buf[pos..pos + 2].copy_from_slice(&DIGIT_PAIRS[d..d + 2]);
        digits += 2;
    }
    while n > 0 || digits <= k {
        pos -= 1;
        buf[pos] = b'0' + (n % 10) as u8;
        n /= 10;
        digits += 1;
    }
    if k > 0 {
        // Shift the integer part left by one and put the point in.
        let point = buf.len() - k;
        buf.copy_within(pos..point, pos - 1);
        pos -= 1;
        buf[point - 1] = b'.';
    }
    if negative {
        pos -= 1;
        buf[pos] = b'-';
    }
    // Only ASCII digits, '.' and '-' were written.
    out.push_str(std::str::from_utf8(&buf[pos..]).unwrap_or_default());
}

/// Whether a byte separates numeric tokens: ASCII whitespace or a comma.
#[inline]
#[must_use]
pub const fn is_separator(b: u8) -> bool {
    SEPARATORS[b as usize]
}

/// [`is_separator`] of every byte: one load instead of a chain of compares
/// in the table loops, where it is asked twice a value.
static SEPARATORS: [bool; 256] = byte_set(b" \t\r\n,\x0b\x0c");

/// A 256-entry membership table of `members`, for the table loops' byte
/// classes (kept in `static`s: a `const` table is copied per use in debug
/// builds).
pub(crate) const fn byte_set(members: &[u8]) -> [bool; 256] {
    let mut table = [false; 256];
    let mut i = 0;
    while i < members.len() {
        table[members[i] as usize] = true;
        i += 1;
    }
    table
}

/// How many `newline` bytes `span` holds (saturated to `u32`) and where the
/// last one is; `None` when it holds none. What the table loops' bulk line
/// counts share.
///
/// Counted in bytes per 255-byte block (which cannot overflow), so that the
/// compares and adds run sixteen or thirty-two at a time; the last break is
/// searched back from the end, only as far as it (the loops' spans do not
/// overlap, so each byte of a table is passed once).
pub(crate) fn line_breaks(span: &[u8], newline: u8) -> Option<(u32, usize)> {
    let breaks: usize = span
        .chunks(255)
        .map(|block| {
            let n = block
                .iter()
                .fold(0u8, |n, &b| n.wrapping_add(u8::from(b == newline)));
            usize::from(n)
        })
        .sum();
    let last = span.iter().rposition(|&b| b == newline)?;
    Some((u32::try_from(breaks).unwrap_or(u32::MAX), last))
}

/// Why [`Scanner::fill_numbers`] stopped short.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Shortfall {
    /// The input ended after `found` numbers; `line` is the scanner's line
    /// before it looked for the next one (where the last one was read).
    Ended { found: usize, line: u32 },
    /// A token is not a finite number.
    Invalid(ParseError),
}

/// One token of the numeric part of a file, with its 1-based position.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Token<'a> {
    /// The bytes of the token.
    pub text: &'a [u8],
    /// 1-based line.
    pub line: u32,
    /// 1-based column (bytes).
    pub column: u32,
}

impl Token<'_> {
    /// The token as text for error messages, cut to 40 characters.
    #[must_use]
    pub fn display(&self) -> String {
        let s = decode_text(self.text);
        if s.chars().count() > 40 {
            let mut cut: String = s.chars().take(40).collect();
            cut.push('…');
            cut
        } else {
            s
        }
    }
}

fn token_bytes(input: &[u8]) -> IResult<&[u8], &[u8]> {
    take_while1(|b: u8| !is_separator(b)).parse(input)
}

/// A cursor over bytes that yields separator-delimited tokens and keeps the
/// line and column of each.
#[derive(Debug, Clone)]
pub struct Scanner<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: u32,
    line_start: usize,
}

impl<'a> Scanner<'a> {
    /// A scanner at the start of `bytes`, whose first line is `first_line`.
    #[must_use]
    pub fn new(bytes: &'a [u8], first_line: u32) -> Self {
        Scanner {
            bytes,
            pos: 0,
            line: first_line,
            line_start: 0,
        }
    }

    /// Bytes not yet consumed.
    #[must_use]
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// The current 1-based line: where the last token ended, or where the
    /// input ended. For the line of a token about to be read, see
    /// [`next_line`](Self::next_line).
    #[must_use]
    pub fn line(&self) -> u32 {
        self.line
    }

    /// The 1-based line on which the next token starts (skipping the
    /// separators before it), for errors about a value not yet read.
    pub fn next_line(&mut self) -> u32 {
        self.skip_separators();
        self.line
    }

    #[inline(always)]
    fn skip_separators(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if !is_separator(b) {
                break;
            }
            self.pos += 1;
            if b == b'\n' {
                self.line = self.line.saturating_add(1);
                self.line_start = self.pos;
            }
        }
    }

    /// The next token, or `None` at the end.
    pub fn next_token(&mut self) -> Option<Token<'a>> {
        self.skip_separators();
        let rest = &self.bytes[self.pos..];
        let (after, text) = token_bytes(rest).ok()?;
        let column = u32::try_from(self.pos - self.line_start + 1).unwrap_or(u32::MAX);
        self.pos += rest.len() - after.len();
        Some(Token {
            text,
            line: self.line,
            column,
        })
    }

    /// The next token as a finite number; `expected` names it in errors.
    pub fn number(&mut self, expected: &'static str) -> Result<f64, ParseError> {
        let line = self.line;
        self.next_number(expected).unwrap_or_else(|| {
            Err(ParseError::new(
                line,
                0,
                ParseErrorKind::UnexpectedEof { expected },
            ))
        })
    }

    /// The next token as a finite number, or `None` at the end of the input.
    ///
    /// The same as [`next_token`](Self::next_token) then
    /// [`number_from_token`], but a plain decimal is scanned and converted in
    /// one pass (the candela table is almost all plain decimals); anything
    /// else is delimited and handed to [`parse_f64`].
    #[inline(always)]
    pub fn next_number(&mut self, expected: &'static str) -> Option<Result<f64, ParseError>> {
        self.skip_separators();
        let rest = &self.bytes[self.pos..];
        if let Some((value, len)) = decimal_prefix(rest) {
            if rest.get(len).is_none_or(|&b| is_separator(b)) {
                self.pos += len;
                return Some(Ok(value));
            }
        }
        self.next_number_slow(expected)
    }

    /// Fills `out` with the next `out.len()` numbers, as that many
    /// [`next_number`](Self::next_number) calls would: the same values, the
    /// same errors, and the scanner before the same next token (it may stand
    /// past the separator after the last value).
    ///
    /// The candela table's loop: the cursor is a local, written back only
    /// around the general path and at the end, so it stays in a register
    /// (through `&mut self` every byte's step was a store), and the lines are
    /// counted then, over the bytes passed, rather than at every separator.
    pub(crate) fn fill_numbers(
        &mut self,
        out: &mut [f64],
        expected: &'static str,
    ) -> Result<(), Shortfall> {
        let bytes = self.bytes;
        let mut pos = self.pos;
        // Where the last value ended: `line()` before the next one is the
        // line there (the separator taken with it may be a line break).
        let mut value_end = pos;
        for (found, slot) in out.iter_mut().enumerate() {
            while let Some(&b) = bytes.get(pos) {
                if !is_separator(b) {
                    break;
                }
                pos += 1;
            }
            let rest = &bytes[pos..];
            if let Some((value, len)) = decimal_prefix(rest) {
                match rest.get(len) {
                    // The separator that ends the value is taken with it:
                    // the next value usually follows it at once.
                    Some(&b) if is_separator(b) => {
                        value_end = pos + len;
                        pos += len + 1;
                        *slot = value;
                        continue;
                    }
                    None => {
                        pos += len;
                        value_end = pos;
                        *slot = value;
                        continue;
                    }
                    Some(_) => {}
                }
            }
            // The general path, on the scanner itself, its lines counted up
            // to here first.
            self.count_lines_to(value_end);
            let line_before = self.line;
            self.count_lines_to(pos);
            match self.next_number_slow(expected) {
                Some(Ok(value)) => *slot = value,
                Some(Err(e)) => return Err(Shortfall::Invalid(e)),
                None => {
                    return Err(Shortfall::Ended {
                        found,
                        line: line_before,
                    });
                }
            }
            pos = self.pos;
            value_end = pos;
        }
        self.count_lines_to(pos);
        Ok(())
    }

    /// Moves the cursor forward to `to`, counting the line breaks on the way
    /// (one pass the compiler vectorises, instead of a test a separator).
    fn count_lines_to(&mut self, to: usize) {
        if let Some((breaks, last)) = line_breaks(&self.bytes[self.pos..to], b'\n') {
            self.line = self.line.saturating_add(breaks);
            self.line_start = self.pos + last + 1;
        }
        self.pos = to;
    }

    /// The general path of [`next_number`](Self::next_number), kept out of
    /// line so the plain-decimal loop stays small.
    #[cold]
    #[inline(never)]
    fn next_number_slow(&mut self, expected: &'static str) -> Option<Result<f64, ParseError>> {
        let tok = self.next_token()?;
        Some(number_from_token(&tok, expected))
    }

    /// The next token as a whole number (`37` or `37.0`) within `range`.
    pub fn integer(
        &mut self,
        expected: &'static str,
        range: std::ops::RangeInclusive<i64>,
    ) -> Result<i64, ParseError> {
        let line = self.line;
        let tok = self
            .next_token()
            .ok_or_else(|| ParseError::new(line, 0, ParseErrorKind::UnexpectedEof { expected }))?;
        let value = number_from_token(&tok, expected)?;
        let rounded = value.round();
        if (value - rounded).abs() > 1e-6
            || !(*range.start() as f64..=*range.end() as f64).contains(&rounded)
        {
            return Err(ParseError::new(
                tok.line,
                tok.column,
                ParseErrorKind::OutOfRange {
                    what: expected,
                    expected: "a whole number in range",
                    found: tok.display(),
                },
            ));
        }
        Ok(rounded as i64)
    }
}

/// Reads a token as a finite number, with a located error otherwise.
pub fn number_from_token(tok: &Token<'_>, expected: &'static str) -> Result<f64, ParseError> {
    match parse_f64(tok.text) {
        Some(v) if v.is_finite() => Ok(v),
        Some(_) => Err(ParseError::new(
            tok.line,
            tok.column,
            ParseErrorKind::NotFinite {
                what: expected,
                found: tok.display(),
            },
        )),
        None => Err(ParseError::new(
            tok.line,
            tok.column,
            ParseErrorKind::NotANumber {
                expected,
                found: tok.display(),
            },
        )),
    }
}

/// Decodes text: UTF-8 when valid, otherwise byte by byte as CP1252 (Latin-1
/// with the CP1252 printable characters in 0x80–0x9F). Never fails.
///
/// The only text decoder of the readers: IES and EULUMDAT text fields (and
/// excerpts in errors) go through it, so the same bytes read the same in
/// both formats.
#[must_use]
pub fn decode_text(bytes: &[u8]) -> String {
    match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|&b| cp1252(b)).collect(),
    }
}

fn cp1252(b: u8) -> char {
    const HIGH: [char; 32] = [
        '€', '\u{81}', '‚', 'ƒ', '„', '…', '†', '‡', 'ˆ', '‰', 'Š', '‹', 'Œ', '\u{8d}', 'Ž',
        '\u{8f}', '\u{90}', '‘', '’', '“', '”', '•', '–', '—', '˜', '™', 'š', '›', 'œ', '\u{9d}',
        'ž', 'Ÿ',
    ];
    match b {
        0x80..=0x9f => HIGH[usize::from(b - 0x80)],
        _ => char::from(b),
    }
}

/// Strips a UTF-8 byte order mark.
#[must_use]
pub fn strip_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes)
}

/// Splits bytes into lines ending in LF, CRLF or a lone CR, without the ending.
///
/// Yields `(line_number, bytes, offset_after_line)`.
pub fn lines(bytes: &[u8]) -> impl Iterator<Item = (u32, &[u8], usize)> + '_ {
    let mut pos = 0usize;
    let mut line = 0u32;
    std::iter::from_fn(move || {
        if pos >= bytes.len() {
            return None;
        }
        let start = pos;
        let mut end = pos;
        while end < bytes.len() && bytes[end] != b'\n' && bytes[end] != b'\r' {
            end += 1;
        }
        let mut next = end;
        if next < bytes.len() {
            if bytes[next] == b'\r' && bytes.get(next + 1) == Some(&b'\n') {
                next += 2;
            } else {
                next += 1;
            }
        }
        pos = next;
        line += 1;
        Some((line, &bytes[start..end], next))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn fast_path_matches_std() {
        for s in [
            "0",
            "1",
            "-1",
            "37.0",
            "0.5",
            "123.456",
            "-0.001",
            "1000",
            "99999.9999",
            ".5",
            "5.",
            "+3.25",
            "1e3",
            "2.5E-2",
            "12345678901234567890",
            "0.1234567890123456789",
        ] {
            let std: f64 = s.parse().unwrap();
            assert_eq!(parse_f64(s.as_bytes()), Some(std), "{s}");
        }
    }

    #[test]
    fn push_f64_reads_back_exactly() {
        for v in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            37.0,
            0.5,
            0.05,
            123.45,
            -0.001,
            1e-7,
            1e20,
            1234.5678,
            0.1 + 0.2,
            952.5,
            1.00001,
            99999.9999,
            5e-5,
            f64::MAX,
        ] {
            let mut s = String::new();
            push_f64(&mut s, v);
            assert_eq!(s.parse::<f64>().unwrap(), v, "{v} written as {s}");
            assert!(!s.ends_with(".0") && !s.contains(".0 "), "{s}");
        }
        let mut s = String::new();
        push_f64(&mut s, 0.05);
        push_f64(&mut s, -3.0);
        assert_eq!(s, "0.05-3");
    }

    #[test]
    fn derived_values_lose_their_binary_noise() {
        for (v, want) in [
            (420.59999999999997, "420.6"),
            (8100.800000000001, "8100.8"),
            (0.1 + 0.2, "0.3"),
            (1.0 / 3.0, "0.3333333333"),
            (123_456.789_012_345, "123456.789"),
            (-2.5e-7 * 3.0, "-0.00000075"),
        ] {
            let mut s = String::new();
            push_f64(&mut s, round_derived(v));
            assert_eq!(s, want, "{v}");
            let r = round_derived(v);
            assert!((r - v).abs() <= 5e-10 * v.abs(), "{v} → {r}");
        }
        assert_eq!(round_derived(f64::MAX), f64::MAX);
        assert_eq!(round_derived(0.0), 0.0);
        assert!(round_derived(f64::NAN).is_nan());
        assert_eq!(round_derived(5e-324), 5e-324);
    }

    #[test]
    fn refuses_non_numbers() {
        for s in ["", "-", ".", "abc", "1.2.3", "1,5", "12a", "--1"] {
            assert_eq!(parse_f64(s.as_bytes()), None, "{s:?}");
        }
        assert!(parse_f64(b"inf").is_some_and(|v| v.is_infinite()));
        assert!(parse_f64(b"NaN").is_some_and(f64::is_nan));
    }

    #[test]
    fn scanner_tracks_lines_and_commas() {
        let mut s = Scanner::new(b"1,2  3\r\n\r\n 4\r5\n", 10);
        let toks: Vec<_> = std::iter::from_fn(|| s.next_token())
            .map(|t| (decode_text(t.text), t.line, t.column))
            .collect();
        assert_eq!(
            toks,
            vec![
                ("1".into(), 10, 1),
                ("2".into(), 10, 3),
                ("3".into(), 10, 6),
                ("4".into(), 12, 2),
                ("5".into(), 12, 4),
            ]
        );
    }

    #[test]
    fn integers_accept_trailing_zero_fraction() {
        let mut s = Scanner::new(b"37.0 2.5", 1);
        assert_eq!(s.integer("count", 0..=100).unwrap(), 37);
        let e = s.integer("count", 0..=100).unwrap_err();
        assert_eq!((e.line, e.column), (1, 6));
    }

    #[test]
    fn decodes_latin1_and_utf8() {
        assert_eq!(decode_text(b"caf\xe9"), "café");
        assert_eq!(decode_text("café".as_bytes()), "café");
        assert_eq!(decode_text(b"\x93q\x94"), "“q”");
    }

    #[test]
    fn lines_handle_every_ending() {
        let l: Vec<_> = lines(b"a\r\nb\rc\nd")
            .map(|(n, b, _)| (n, b.to_vec()))
            .collect();
        assert_eq!(
            l,
            vec![
                (1, b"a".to_vec()),
                (2, b"b".to_vec()),
                (3, b"c".to_vec()),
                (4, b"d".to_vec())
            ]
        );
    }

    /// From `skip` numbers in (the table starts after the header's), a fill
    /// of `want` against `want` `next_number` calls: the same values, the
    /// same stop, and the scanner before the same next token.
    fn fill_agrees(text: &[u8], skip: usize, want: usize) -> Result<(), String> {
        let mut filled = Scanner::new(text, 3);
        let mut stepped = Scanner::new(text, 3);
        for _ in 0..skip {
            let _ = filled.next_number("n");
            let _ = stepped.next_number("n");
        }
        let mut out = vec![f64::NAN; want];
        let got = filled.fill_numbers(&mut out, "n");
        let mut expected = Ok(());
        let mut values = Vec::new();
        for found in 0..want {
            let line = stepped.line();
            match stepped.next_number("n") {
                Some(Ok(v)) => values.push(v),
                Some(Err(e)) => {
                    expected = Err(Shortfall::Invalid(e));
                    break;
                }
                None => {
                    expected = Err(Shortfall::Ended { found, line });
                    break;
                }
            }
        }
        let bits = |v: &[f64]| v.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        if got != expected || bits(&out[..values.len()]) != bits(&values) {
            return Err(format!(
                "{got:?} vs {expected:?} on {:?}",
                String::from_utf8_lossy(text)
            ));
        }
        // The fill may have taken the separator after its last value.
        if got.is_ok() {
            filled.skip_separators();
            stepped.skip_separators();
        }
        let at = |s: &Scanner<'_>| (s.pos, s.line, s.line_start);
        if at(&filled) != at(&stepped) {
            return Err(format!("at {:?} vs {:?}", at(&filled), at(&stepped)));
        }
        Ok(())
    }

    #[test]
    fn separators_are_ascii_whitespace_and_the_comma() {
        for b in 0..=255u8 {
            let want = matches!(b, b' ' | b'\t' | b'\r' | b'\n' | b',' | 0x0b | 0x0c);
            assert_eq!(is_separator(b), want, "{b:#04x}");
        }
    }

    #[test]
    fn fill_numbers_counts_lines_over_long_spans() {
        // Line breaks counted in blocks of 255 bytes: a table of many lines,
        // cut short, with an odd token (the general path) and an error in it.
        let mut text = String::new();
        for k in 0..900 {
            text.push_str(if k % 7 == 6 { "12.5\r\n" } else { "0.25 " });
        }
        text.push_str("1e3 7\n\n");
        let len = text.split_ascii_whitespace().count();
        for want in [1, 299, 300, len - 1, len, len + 1] {
            fill_agrees(text.as_bytes(), 0, want).unwrap();
        }
        let bad = text.replace("1e3", "1x3");
        fill_agrees(bad.as_bytes(), 2, len).unwrap();
    }

    proptest! {
        #[test]
        fn parse_matches_std_on_decimals(m in 0u64..10_000_000_000, k in 0usize..12, neg: bool) {
            let digits = m.to_string();
            let s = if k == 0 || k >= digits.len() {
                digits.clone()
            } else {
                format!("{}.{}", &digits[..digits.len() - k], &digits[digits.len() - k..])
            };
            let s = if neg { format!("-{s}") } else { s };
            prop_assert_eq!(parse_f64(s.as_bytes()), s.parse::<f64>().ok());
        }

        #[test]
        fn next_number_matches_token_then_parse(
            text in proptest::collection::vec(
                proptest::sample::select(b"0123456789.-+eE, \t\r\nx".to_vec()), 0..40),
        ) {
            let mut fused = Scanner::new(&text, 1);
            let mut plain = Scanner::new(&text, 1);
            loop {
                let a = fused.next_number("n");
                let b = plain.next_token().map(|t| number_from_token(&t, "n"));
                prop_assert_eq!(&a, &b, "{:?}", String::from_utf8_lossy(&text));
                prop_assert_eq!(fused.line(), plain.line());
                if a.is_none() {
                    break;
                }
            }
        }

        #[test]
        fn next_number_matches_on_any_bytes(
            text in proptest::collection::vec(
                prop_oneof![any::<u8>(), proptest::sample::select(b"0123456789. ".to_vec())], 0..40),
        ) {
            let mut fused = Scanner::new(&text, 1);
            let mut plain = Scanner::new(&text, 1);
            loop {
                let a = fused.next_number("n");
                let b = plain.next_token().map(|t| number_from_token(&t, "n"));
                prop_assert_eq!(&a, &b);
                if a.is_none() {
                    break;
                }
            }
        }

        #[test]
        fn fill_numbers_matches_next_number(
            text in proptest::collection::vec(
                prop_oneof![
                    4 => proptest::sample::select(b"0123456789. ,\n\r\t".to_vec()),
                    1 => any::<u8>(),
                ], 0..60),
            want in 0usize..12,
            skip in 0usize..3,
        ) {
            fill_agrees(&text, skip, want).map_err(TestCaseError::fail)?;
        }

        #[test]
        fn long_decimals_match_std(m in 1_000_000_000_000_000u64..=u64::MAX, k in 0usize..23, neg: bool) {
            // 16 to 20 digits (the 20-digit ones go to the standard parser),
            // the dot anywhere, also left of all digits.
            let digits = m.to_string();
            let s = if k == 0 {
                digits.clone()
            } else if k < digits.len() {
                format!("{}.{}", &digits[..digits.len() - k], &digits[digits.len() - k..])
            } else {
                format!("0.{}{digits}", "0".repeat(k - digits.len()))
            };
            let s = if neg { format!("-{s}") } else { s };
            let expected = s.parse::<f64>().ok();
            prop_assert_eq!(parse_f64(s.as_bytes()).map(f64::to_bits), expected.map(f64::to_bits), "{}", s);
            let mut sc = Scanner::new(s.as_bytes(), 1);
            prop_assert_eq!(sc.next_number("n").map(|r| r.map(f64::to_bits)), expected.map(|v| Ok(v.to_bits())));
        }

        #[test]
        fn long_integers_round_ties_to_even(n in (1u64 << 53)..10_000_000_000_000_000_000) {
            // Past 2⁵³ consecutive doubles are 2, 4, … apart, so a random
            // integer is often exactly halfway between two: the ties.
            let s = n.to_string();
            prop_assert_eq!(parse_f64(s.as_bytes()).map(f64::to_bits), s.parse::<f64>().ok().map(f64::to_bits), "{}", s);
        }

        #[test]
        fn long_fractions_round_ties_to_even(bits in 2f64.powi(50).to_bits()..2f64.powi(53).to_bits(), above: bool) {
            // The decimal exactly halfway between a double of 16 digits and
            // the next one (at least a quarter apart from 2⁵⁰ on, so the
            // midpoint is a whole number of eighths: three fraction digits,
            // 19 in all), and an eighth past it.
            let eighths = (f64::from_bits(bits) * 8.0) as u64;
            let step = ((f64::from_bits(bits + 1) - f64::from_bits(bits)) * 8.0) as u64;
            let mid = eighths + step / 2 + u64::from(above);
            let s = format!("{}.{:03}", mid / 8, (mid % 8) * 125);
            prop_assert_eq!(parse_f64(s.as_bytes()).map(f64::to_bits), s.parse::<f64>().ok().map(f64::to_bits), "{}", s);
        }

        #[test]
        fn swar_matches_std(int in 0u64..100_000_000, frac in 0u64..1_000_000_000_000_000, k in 0usize..16, tail in "[ ,\n]{0,9}") {
            // Fractions of up to 15 digits: the one-word, the two-word and
            // (past 15 digits in all) the byte-wise paths.
            let f = format!("{frac:015}");
            let s = format!("{int}.{}{tail}", &f[..k]);
            let token = s.trim_end_matches([' ', ',', '\n']);
            let mut sc = Scanner::new(s.as_bytes(), 1);
            let expected = token.parse::<f64>().ok();
            prop_assert_eq!(sc.next_number("n").and_then(|r| r.ok()), expected, "{:?}", s);
        }

        #[test]
        fn push_f64_round_trips(v in proptest::num::f64::NORMAL | proptest::num::f64::ZERO | proptest::num::f64::SUBNORMAL) {
            let mut s = String::new();
            push_f64(&mut s, v);
            prop_assert_eq!(s.parse::<f64>().unwrap(), v, "{}", s);
        }

        /// The fast path writes what `{}` writes (but `0` for −0).
        #[test]
        fn push_f64_is_the_shortest_text(v in proptest::num::f64::NORMAL, m in -1_000_000_000_000i64..1_000_000_000_000, k in 0u32..16) {
            let decimal = m as f64 / 10f64.powi(k as i32);
            for v in [v, decimal, v.rem_euclid(1000.0)] {
                let mut s = String::new();
                push_f64(&mut s, v);
                prop_assert_eq!(s, format!("{v}"));
            }
        }

        /// The scaled integer printer writes m·10⁻ᵏ as the decimal text
        /// formatting m and inserting the point would.
        #[test]
        fn push_scaled_prints_the_decimal(m in 0u64..1_000_000_000_000_000, k in 0usize..5,
                negative in any::<bool>()) {
            let digits = format!("{m:0>width$}", width = k + 1);
            let (int, frac) = digits.split_at(digits.len() - k);
            let sign = if negative && m != 0 { "-" } else { "" };
            let want = if k == 0 { format!("{sign}{int}") } else { format!("{sign}{int}.{frac}") };
            let mut s = String::from("x");
            let mf = m as f64 * if negative { -1.0 } else { 1.0 };
            // m up to 10¹⁵ is exact in f64.
            push_scaled(&mut s, mf, k);
            prop_assert_eq!(&s[1..], want.as_str());
        }

        #[test]
        fn parse_never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..30)) {
            let _ = parse_f64(&bytes);
        }
    }
}
