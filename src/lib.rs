//! nearly-smooth facade
