//! The oil-temperature law of the films: how the film viscosities follow the oil supply
//! temperature and a viscosity scale, from the model's oil (Walther fit) and film temperatures.
//! `Simulator::set_oil` applies it; the FMU's oil inputs and the CLI's oil options both reach it.

use super::simulator::SimError;
use crate::model::viscosity::WaltherOil;
use crate::model::RotorModel;

/// Oil supply temperature [K] at which a model file's film temperatures and viscosities hold
/// (90 degC).
pub const NOMINAL_SUPPLY_TEMPERATURE: f64 = 363.15;

const KELVIN: f64 = 273.15;

/// How one film's viscosity follows the oil.
#[derive(Debug, Clone, Copy, PartialEq)]
enum FilmLaw {
    /// The model gives the film temperature [K] (at the nominal supply temperature).
    Temperature(f64),
    /// The model gives the viscosity directly.
    Viscosity,
}

/// The film viscosity scales of the model's bearings as functions of the oil supply
/// temperature and the viscosity scale.
#[derive(Debug, Clone, PartialEq)]
pub struct OilLaw {
    oil: Option<WaltherOil>,
    /// Per model bearing: [inner, outer] (a plain journal's one film is inner).
    films: Vec<[FilmLaw; 2]>,
}

impl OilLaw {
    /// From the model's `oil` and `film_temperatures` (films matched by bearing name).
    pub fn new(model: &RotorModel) -> Result<Self, SimError> {
        let oil = match &model.oil {
            Some(o) => Some(o.walther().map_err(|e| {
                SimError::Model(format!("oil '{}' of model '{}': {e}", o.name, model.name))
            })?),
            None => None,
        };
        let mut films = vec![[FilmLaw::Viscosity; 2]; model.bearings.len()];
        for ft in &model.film_temperatures {
            if let Some(i) = model.bearings.iter().position(|b| b.name == ft.bearing) {
                for (k, t) in [ft.inner, ft.outer].into_iter().enumerate() {
                    if let Some(t) = t {
                        films[i][k] = FilmLaw::Temperature(t);
                    }
                }
            }
        }
        Ok(OilLaw { oil, films })
    }

    /// Number of bearings the law covers (the model's).
    pub fn bearing_count(&self) -> usize {
        self.films.len()
    }

    /// Viscosity scales [inner, outer] of bearing `i` at supply temperature `supply` [K] and
    /// viscosity scale `scale`: with an oil, a film given by temperature T runs at
    /// T + (supply - nominal) and scales by mu(that) / mu(T); a film given by viscosity scales by
    /// mu(supply) / mu(nominal); everything times `scale`. Without an oil: `scale`.
    pub fn scales(&self, i: usize, supply: f64, scale: f64) -> [f64; 2] {
        let Some(oil) = &self.oil else {
            return [scale; 2];
        };
        let rise = supply - NOMINAL_SUPPLY_TEMPERATURE;
        self.films[i].map(|law| match law {
            FilmLaw::Temperature(t) => {
                scale * oil.dynamic_viscosity(t + rise - KELVIN) / oil.dynamic_viscosity(t - KELVIN)
            }
            FilmLaw::Viscosity => {
                scale
                    * (oil.dynamic_viscosity(supply - KELVIN)
                        / oil.dynamic_viscosity(NOMINAL_SUPPLY_TEMPERATURE - KELVIN))
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{load_model_file, reference_model};

    #[test]
    fn the_law_follows_walther_from_the_film_temperatures() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/models/reference-turbo-oil-temperature.toml");
        let model = load_model_file(&path).unwrap();
        let law = OilLaw::new(&model).unwrap();
        // At the nominal supply temperature the model's viscosities hold exactly.
        for i in 0..2 {
            assert_eq!(law.scales(i, NOMINAL_SUPPLY_TEMPERATURE, 1.0), [1.0; 2]);
        }
        // 30 K hotter oil: every film 30 K hotter (film temperatures 130/110 and 150/120 degC),
        // viscosity ratio from the Walther law fitted here through the file's catalogue points.
        let oil = WaltherOil::fit(40.0, 64.0, 100.0, 11.0, 855.0, 6.5e-4).unwrap();
        let ratio = |t: f64| oil.dynamic_viscosity(t + 30.0) / oil.dynamic_viscosity(t);
        let want = [[ratio(130.0), ratio(110.0)], [ratio(150.0), ratio(120.0)]];
        for (b, want) in want.iter().enumerate() {
            let s = law.scales(b, NOMINAL_SUPPLY_TEMPERATURE + 30.0, 2.0);
            for f in 0..2 {
                assert!((s[f] - 2.0 * want[f]).abs() < 1e-9, "{s:?} vs {want:?}");
                assert!(s[f] < 2.0);
            }
        }
        // Without an oil: the scale alone.
        let plain = OilLaw::new(&reference_model()).unwrap();
        assert_eq!(plain.scales(1, 400.0, 0.5), [0.5; 2]);
    }
}
