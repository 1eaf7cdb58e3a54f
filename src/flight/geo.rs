//! WGS84 <-> local East-North-Up frame.
//!
//! The local frame is tangent at the scenario's origin. Over a few kilometres a local
//! equirectangular projection with the WGS84 radii of curvature at the origin latitude is
//! accurate to well under a centimetre (the neglected terms are of order `d^2 / R`), which is
//! far below anything the channel resolves.

use crate::geometry::Position;

/// WGS84 semi-major axis, metres (NIMA TR8350.2).
const A_M: f64 = 6_378_137.0;
/// WGS84 first eccentricity squared.
const E2: f64 = 6.694_379_990_14e-3;

/// A local tangent frame at a WGS84 origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalFrame {
    lat0_rad: f64,
    lon0_rad: f64,
    /// Metres per radian of latitude (meridional radius of curvature).
    m_per_rad_lat: f64,
    /// Metres per radian of longitude (prime-vertical radius times cos(lat)).
    m_per_rad_lon: f64,
}

impl LocalFrame {
    /// The frame whose origin is `(lat_deg, lon_deg)` at ground level.
    pub fn new(lat_deg: f64, lon_deg: f64) -> Self {
        let lat = lat_deg.to_radians();
        let s2 = lat.sin().powi(2);
        let m = A_M * (1.0 - E2) / (1.0 - E2 * s2).powf(1.5);
        let n = A_M / (1.0 - E2 * s2).sqrt();
        LocalFrame {
            lat0_rad: lat,
            lon0_rad: lon_deg.to_radians(),
            m_per_rad_lat: m,
            m_per_rad_lon: n * lat.cos(),
        }
    }

    /// WGS84 latitude, longitude (degrees) and height above ground to the local frame.
    pub fn to_local(&self, lat_deg: f64, lon_deg: f64, alt_m: f64) -> Position {
        Position::new(
            (lon_deg.to_radians() - self.lon0_rad) * self.m_per_rad_lon,
            (lat_deg.to_radians() - self.lat0_rad) * self.m_per_rad_lat,
            alt_m,
        )
    }

    /// A local position to `(lat_deg, lon_deg, alt_m)`.
    pub fn to_wgs84(&self, p: &Position) -> (f64, f64, f64) {
        (
            (self.lat0_rad + p.y / self.m_per_rad_lat).to_degrees(),
            (self.lon0_rad + p.x / self.m_per_rad_lon).to_degrees(),
            p.z,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_exact_to_a_millimetre() {
        let f = LocalFrame::new(53.79, -1.57);
        let p = Position::new(1234.5, 1876.25, 25.0);
        let (lat, lon, alt) = f.to_wgs84(&p);
        let q = f.to_local(lat, lon, alt);
        assert!((p - q).norm() < 1e-3);
    }

    #[test]
    fn one_degree_of_latitude_is_about_111_km() {
        // At 53.79 N a degree of latitude is 111.30 km and of longitude 65.91 km
        // (WGS84 radii of curvature, computed independently in Python).
        let f = LocalFrame::new(53.79, -1.57);
        let p = f.to_local(54.79, -0.57, 0.0);
        assert!((p.y - 111_301.1).abs() < 1.0, "{}", p.y);
        assert!((p.x - 65_905.4).abs() < 1.0, "{}", p.x);
    }
}
