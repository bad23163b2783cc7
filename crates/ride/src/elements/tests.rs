use super::*;

/// One mass on one spring to ground through a "tyre": K = k, M = m.
#[test]
fn single_mass_assembles_scalar_matrices() {
    let m = Mechanism {
        coordinates: vec![Coordinate { name: "z".into(), inertia: 2.0 }],
        springs: vec![],
        tyres: vec![Tyre { name: "t".into(), wheel: 0, road: 0, stiffness: 8.0, damping: 1.0 }],
        ..Mechanism::default()
    };
    let ss = m.state_space();
    assert_eq!(ss.a[(1, 0)], -4.0);
    assert_eq!(ss.a[(1, 1)], -0.5);
    assert_eq!(ss.b_r[(1, 0)], 4.0);
    assert_eq!(ss.b_v[(1, 0)], 0.5);
}

#[test]
fn spring_between_body_point_and_wheel_is_symmetric_outer_product() {
    let m = Mechanism {
        coordinates: ["z", "theta", "w"]
            .iter()
            .map(|&n| Coordinate { name: n.into(), inertia: 1.0 })
            .collect(),
        springs: vec![SpringDamper {
            name: "s".into(),
            upper: Point::on_beam(0, 1, 2.0),
            lower: Point::coordinate(2),
            stiffness: 3.0,
            damping: 0.0,
        }],
        tyres: vec![],
        ..Mechanism::default()
    };
    let k = m.stiffness_matrix();
    // g = (1, 2, -1): K = 3 g gᵀ.
    let expected = [[3.0, 6.0, -3.0], [6.0, 12.0, -6.0], [-3.0, -6.0, 3.0]];
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(k[(i, j)], expected[i][j]);
        }
    }
}

#[test]
fn negative_stiffness_is_rejected_with_its_name() {
    let m = Mechanism {
        coordinates: vec![Coordinate { name: "z".into(), inertia: 1.0 }],
        springs: vec![],
        tyres: vec![Tyre {
            name: "tyre FR".into(),
            wheel: 0,
            road: 0,
            stiffness: -1.0,
            damping: 0.0,
        }],
        ..Mechanism::default()
    };
    let e = m.validate().unwrap_err().to_string();
    assert!(e.contains("stiffness of tyre FR") && e.contains("-1"), "{e}");
}

/// Body (heave, pitch) and two wheels on struts at l = ±1.5 m, for the inerter and bar
/// tests.
fn beam_on_two_struts() -> Mechanism {
    let strut = |name: &'static str, l: f64, wheel: usize| SpringDamper {
        name: name.into(),
        upper: Point::on_beam(0, 1, l),
        lower: Point::coordinate(wheel),
        stiffness: 1000.0,
        damping: 10.0,
    };
    Mechanism {
        coordinates: [("z", 400.0), ("theta", 300.0), ("w1", 40.0), ("w2", 30.0)]
            .iter()
            .map(|&(n, m)| Coordinate { name: n.into(), inertia: m })
            .collect(),
        springs: vec![strut("front", 1.5, 2), strut("rear", -1.5, 3)],
        ..Mechanism::default()
    }
}

#[test]
fn an_inerter_adds_its_inertance_times_g_g_transposed_to_the_mass_matrix() {
    let mut m = beam_on_two_struts();
    m.inerters.push(Inerter {
        name: "inerter".into(),
        upper: Point::on_beam(0, 1, 1.5),
        lower: Point::coordinate(2),
        inertance: 20.0,
    });
    assert!(!m.has_diagonal_mass());
    // g = (1, 1.5, −1, 0): M = diag(400, 300, 40, 30) + 20 g gᵀ.
    let g = [1.0, 1.5, -1.0, 0.0];
    let diag = [400.0, 300.0, 40.0, 30.0];
    let mass = m.mass_matrix();
    for i in 0..4 {
        for j in 0..4 {
            let want = if i == j { diag[i] } else { 0.0 } + 20.0 * g[i] * g[j];
            assert_eq!(mass[(i, j)], want, "M[{i}][{j}]");
        }
    }
    // The state space solves with M: M·(M⁻¹K) = K.
    let ss = m.state_space();
    let k = m.stiffness_matrix();
    let mk = -(&mass * ss.a.view((4, 0), (4, 4)));
    assert!((mk - k).amax() < 1e-9);
    m.inerters[0].inertance = -1.0;
    let e = m.validate().unwrap_err().to_string();
    assert!(e.contains("inertance of inerter") && e.contains("-1"), "{e}");
}

#[test]
fn an_anti_roll_bar_adds_its_rate_on_the_difference_of_two_deflections() {
    let mut m = beam_on_two_struts();
    let before = m.stiffness_matrix();
    m.bars.push(AntiRollBar {
        name: "bar".into(),
        right: 0,
        left: 1,
        roll_stiffness: 8000.0,
        track: 2.0,
    });
    // h = g_front − g_rear = (0, 3, −1, 1); rate k/d² = 2000 N/m.
    let h = [0.0, 3.0, -1.0, 1.0];
    let added = m.stiffness_matrix() - before;
    for i in 0..4 {
        for j in 0..4 {
            assert_eq!(added[(i, j)], 2000.0 * h[i] * h[j], "K[{i}][{j}]");
        }
    }
    assert_eq!(m.damping_matrix(), beam_on_two_struts().damping_matrix());
    m.bars[0].left = 0;
    assert!(m.validate().is_err());
}
