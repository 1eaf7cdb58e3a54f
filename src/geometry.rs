//! Positions: points in the scenario's local ENU frame (east, north, height above ground),
//! metres. Flight plans, the channel, policies and the xApp all speak it; WGS84 conversion is
//! [`crate::flight::geo`].

use nalgebra::Point3;

/// A position in the local ENU frame, metres (`z` is height above ground).
pub type Position = Point3<f64>;
