//! Quantities with units: parsing "0.25 in", "100 lbf/in", "4.82 mPa*s" into SI values with dimension checks.
