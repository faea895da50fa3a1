//! File formats: IES LM-63 and EULUMDAT, read and written; IES TM-33-23 /
//! ATLA S001 XML, read and written ([`tm33`]); GLDF product containers,
//! read ([`gldf`], feature `gldf`).
//!
//! Each format parses bytes into a [`Photometry`](crate::model::Photometry)
//! and writes a photometry carrying its own header back out. [`read`] and
//! [`parse`] pick the reader by content, [`write()`] the writer by extension,
//! and [`to_ies`] / [`to_ldt`] convert one header into the other.

mod convert;
#[cfg(feature = "gldf")]
pub mod gldf;
pub mod ies;
pub mod ldt;
pub mod lex;
mod read;
pub mod tm33;
mod write;
mod xml;

pub use convert::{to_format, to_ies, to_ldt};
pub use read::{
    DEFAULT_MAX_FILE_BYTES, ReadOptions, parse, parse_with, read, read_file_capped, read_with,
    sniff,
};
pub use write::{
    WriteOptions, csv_field, is_temporary_name, remove_stale_temporaries, to_bytes, write,
    write_atomic,
};

/// Every value × the file's candela scale must be finite and within
/// [`MAX_CANDELA`](crate::model::MAX_CANDELA): finite factors such as
/// `1e300 … 1e300` can still multiply to infinite candela, which no later
/// calculation can use. `what` names the product in the file's own terms.
pub(crate) fn check_absolute_candela(
    what: &'static str,
    values: &[f64],
    scale: f64,
) -> Result<(), crate::error::ParseErrorKind> {
    use crate::error::ParseErrorKind;
    let peak = crate::model::largest_magnitude(values);
    let cd = peak * scale;
    if !scale.is_finite() || !cd.is_finite() {
        return Err(ParseErrorKind::NotFinite {
            what,
            found: format!("{peak} × {scale}"),
        });
    }
    if cd > crate::model::MAX_CANDELA {
        return Err(ParseErrorKind::OutOfRange {
            what,
            expected: "at most 1e30 cd (gonio's bound; the sun is 3e27 cd)",
            found: format!("{peak} × {scale} = {cd:e}"),
        });
    }
    Ok(())
}
