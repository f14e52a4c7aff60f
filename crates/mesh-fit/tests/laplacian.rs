//! laplacian
