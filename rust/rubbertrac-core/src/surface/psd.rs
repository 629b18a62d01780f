//! One-sided power spectral density (Eq. 9 of the paper's model), normalised by Parseval.
