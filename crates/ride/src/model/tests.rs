use super::*;
use crate::models::FullCar;
use crate::RideError;

#[test]
fn every_family_starts_from_its_table_and_the_paper_car_is_full_seat() {
    for f in Family::ALL {
        let m = Model::new(f);
        for (spec, v) in m.parameters() {
            assert_eq!(v.to_bits(), spec.default.to_bits(), "{f} {}", spec.name);
            assert_eq!(m.get(spec.name).unwrap(), v);
        }
        m.validate().unwrap();
    }
    let paper = Model::paper(&Vehicle::default(), &Design::W);
    assert_eq!(paper, Model::new(Family::FullSeat));
    assert_eq!(paper.vehicle(), Some(Vehicle::default()));
    assert_eq!(Model::new(Family::Full).vehicle(), None);
    // The paper car's elements are FullCar's, element for element.
    let car = FullCar::new(&Vehicle::default(), &Design::W).unwrap();
    assert_eq!(paper.mechanism(), car.mechanism);
}

#[test]
fn the_reference_design_is_the_suspension_values() {
    let w: Vec<(&str, f64)> = Model::new(Family::Quarter).suspension();
    assert_eq!(w, [("k", 96_861.0), ("c", 2460.0), ("b", 0.0)]);
    let w = Model::new(Family::FullSeat).suspension();
    let names: Vec<&str> = w.iter().map(|p| p.0).collect();
    assert_eq!(
        names.join(" "),
        "k_front k_rear c_front c_rear b_front b_rear k_arb_front k_arb_rear k_seat c_seat"
    );
    let vars = DesignVariables::default_for(Family::FullSeat);
    assert_eq!(vars.values(&Model::new(Family::FullSeat)), Design::W.to_array());
}

#[test]
fn keys_a_family_lacks_are_errors_naming_the_family_and_its_keys() {
    let e = Model::new(Family::Quarter).get("k_seat").unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with("model quarter has no k_seat: its parameters are sprung_mass, wheel_mass"),
        "{text}"
    );
    assert!(matches!(e, RideError::NotInModel { model: "quarter", .. }));
    let e = Model::new(Family::Half).set("k_arb_front", 1000.0).unwrap_err().to_string();
    assert!(e.contains("model half has no k_arb_front") && e.contains("b_rear"), "{e}");
    assert!(Model::with(Family::Full, &[("k_seat", 1e5)]).is_err());
}

#[test]
fn negative_or_nan_inerters_and_bars_and_unphysical_values_are_refused() {
    let mut m = Model::new(Family::Full);
    for (key, bad) in
        [("b_front", -1.0), ("k_arb_rear", f64::NAN), ("b_rear", 2e4), ("sprung_mass", 0.0)]
    {
        let e = m.set(key, bad).unwrap_err();
        let RideError::InvalidParameter { name, value, expected } = &e else {
            panic!("{e:?}");
        };
        assert!(name.ends_with(key) && (value.to_bits() == bad.to_bits()), "{e}");
        assert!(expected.contains(" to "), "{e}");
    }
    let e = m.set("b_front", -1.0).unwrap_err().to_string();
    assert_eq!(e, "invalid suspension.b_front = -1: expected 0 to 10000 kg");
    // A value set unchecked (an optimizer's) is refused when the model is evaluated.
    let vars = DesignVariables::new(Family::Full, &["k_arb_front"], |_| None).unwrap();
    vars.apply(&mut m, &[-5.0]).unwrap();
    assert!(m.validate().unwrap_err().to_string().contains("suspension.k_arb_front"));
    assert!(m.peaks(&crate::Road::paper_step(), crate::SimOptions::default()).is_err());
}

#[test]
fn design_variables_are_found_once_and_set_from_x() {
    let f = Family::Half;
    let vars = DesignVariables::new(f, &["c_front", "b_rear", "sprung_mass"], |name| {
        (name == "sprung_mass").then_some((900.0, 1200.0))
    })
    .unwrap();
    assert_eq!(vars.names(), ["c_front", "b_rear", "sprung_mass"]);
    assert_eq!(vars.bounds(), [(875.0, 3000.0), (0.0, 500.0), (900.0, 1200.0)]);
    let m = vars.with(&Model::new(f), &[1500.0, 80.0, 1000.0]).unwrap();
    assert_eq!((m.get("c_front").unwrap(), m.get("b_rear").unwrap()), (1500.0, 80.0));
    assert_eq!(m.get("sprung_mass").unwrap(), 1000.0);
    assert_eq!(vars.values(&m), [1500.0, 80.0, 1000.0]);
    // A vehicle key needs its bounds; the count must match; a key once.
    let e = DesignVariables::new(f, &["pitch_inertia"], |_| None).unwrap_err();
    assert!(e.to_string().contains("pitch_inertia") && e.to_string().contains("bounds"), "{e}");
    let e = vars.apply(&mut Model::new(f), &[1.0]).unwrap_err().to_string();
    assert!(e.contains("3 variables (c_front, b_rear, sprung_mass), got 1"), "{e}");
    assert!(DesignVariables::new(f, &["k_rear", "k_rear"], |_| None).is_err());
    assert!(DesignVariables::new(f, &["b_front"], |_| Some((-1.0, 5.0))).is_err());
    assert!(DesignVariables::new(f, &["b_front"], |_| Some((5.0, 1.0))).is_err());
    assert!(DesignVariables::new(f, &["k_seat"], |_| None).is_err());
    for family in Family::ALL {
        let d = DesignVariables::default_for(family);
        assert_eq!(d.names(), family.default_variables());
        assert!(d.contains(&d.values(&Model::new(family))), "{family}: W within its bounds");
    }
}

#[test]
fn inerters_and_bars_appear_in_the_elements_only_where_they_are_not_zero() {
    let m = Model::with(Family::FullSeat, &[("b_rear", 40.0), ("k_arb_front", 2e4)]).unwrap();
    let mech = m.mechanism();
    assert_eq!(mech.inerters.len(), 2);
    assert!(mech.inerters.iter().all(|i| i.inertance == 40.0 && i.name.contains('R')));
    assert_eq!(mech.bars.len(), 1);
    assert_eq!((mech.bars[0].right, mech.bars[0].left), (0, 1));
    assert_eq!(mech.bars[0].track, 1.45);
    assert!(!mech.has_diagonal_mass());
    let q = Model::with(Family::Quarter, &[("b", 30.0)]).unwrap().mechanism();
    assert_eq!(q.mass_matrix()[(0, 1)], -30.0);
    assert!(Model::new(Family::Half).mechanism().inerters.is_empty());
}

#[test]
fn models_are_equal_by_their_familys_values() {
    for f in Family::ALL {
        assert_eq!(Model::new(f), Model::new(f), "{f}");
        let mut m = Model::new(f);
        m.set("tyre_stiffness", 1.5e5).unwrap();
        assert_ne!(m, Model::new(f), "{f}");
    }
    assert_ne!(Model::new(Family::Full), Model::new(Family::FullSeat));
}
