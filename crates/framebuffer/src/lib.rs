//! Colour and depth buffers.
