//! Reading a model, its design variables and their bounds from TOML tables.
use super::*;

fn table(text: &str) -> toml::Table {
    text.parse().unwrap()
}

#[test]
fn a_model_reads_its_family_and_keys_and_writes_them_back() {
    let m = model_of(&table("model = \"quarter\"\nsprung_mass = 400"), &table("b = 20.0")).unwrap();
    assert_eq!(m.family(), Family::Quarter);
    assert_eq!(m.get("sprung_mass").unwrap(), 400.0);
    assert_eq!(m.get("b").unwrap(), 20.0);
    let (v, s) = tables_of(&m);
    assert_eq!(model_of(&v, &s).unwrap(), m);
    assert_eq!(model_of(&toml::Table::new(), &toml::Table::new()).unwrap(), Model::default());
}

#[test]
fn keys_a_model_lacks_or_puts_elsewhere_are_named() {
    let e = |v: &str, s: &str| model_of(&table(v), &table(s)).unwrap_err().to_string();
    assert!(e("model = \"van\"", "").contains("unknown model"), "{}", e("model = \"van\"", ""));
    let k = e("model = \"quarter\"", "k_seat = 1.0");
    assert!(
        k.contains("suspension.k_seat") && k.contains("model quarter") && k.contains("k, c, b"),
        "{k}"
    );
    let k = e("", "sprung_mass = 1.0");
    assert!(k.contains("vehicle parameter") && k.contains("[vehicle]"), "{k}");
    let k = e("model = \"half\"", "k_arb_front = 100.0");
    assert!(k.contains("model half has no suspension parameter"), "{k}");
    let k = e("", "b_front = -1.0");
    assert!(k.contains("suspension.b_front") && k.contains("-1"), "{k}");
}

#[test]
fn variables_take_given_bounds_then_defaults_and_vehicle_keys_need_bounds() {
    let none = GivenBounds::new();
    let v = variables_of(Family::Quarter, None, &none).unwrap();
    assert_eq!(v.names(), ["k", "c"]);
    let names: Vec<String> = ["k_front", "b_front", "tyre_stiffness"].map(String::from).into();
    let e = variables_of(Family::FullSeat, Some(&names), &none).unwrap_err().to_string();
    assert!(e.contains("bounds.tyre_stiffness") && e.contains("[vehicle] key"), "{e}");
    let mut b = GivenBounds::new();
    b.insert("tyre_stiffness".into(), (Some(1.5e5), Some(2.5e5)));
    b.insert("k_front".into(), (Some(8e4), None));
    let v = variables_of(Family::FullSeat, Some(&names), &b).unwrap();
    assert_eq!(v.bounds(), [(8e4, 1e5), (0.0, 500.0), (1.5e5, 2.5e5)]);
    let twice: Vec<String> = ["k", "k"].map(String::from).into();
    let e = variables_of(Family::Quarter, Some(&twice), &none).unwrap_err().to_string();
    assert!(e.contains("listed twice"), "{e}");
    let e = variables_of(Family::Quarter, None, &b).unwrap_err().to_string();
    assert!(e.contains("bounds.k_front") && e.contains("model quarter"), "{e}");
}
