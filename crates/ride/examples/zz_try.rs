use ride::model::*;
use ride::spectral::{RandomRoad, RoadClass};
use ride::{Road, SimOptions};
fn main() {
    for f in Family::ALL {
        let m = Model::new(f);
        for r in [Road::paper_step(), Road::paper_bumps_low(), Road::paper_bumps_high()] {
            let p = m.peaks(&r, SimOptions::default()).unwrap();
            let s: Vec<String> =
                p.metrics().map(|(m, v)| format!("{}={:.5}", m.code(), v)).collect();
            println!("{f} {} steps {} decay {:.3}", s.join(" "), p.steps, p.decay_time);
        }
        let s = m.stochastic(&RandomRoad::class(RoadClass::C, 20.0)).unwrap();
        let v: Vec<String> = s.metrics().map(|(m, v)| format!("{}={:.5}", m.code(), v)).collect();
        println!("{f} C: {} freq {} err {:.2e}", v.join(" "), s.frequencies, s.relative_error);
        println!("   wheels {:?} seat {:?}", s.wheels(), s.seat_deflection_velocity);
        let modes = m.modes().unwrap();
        println!(
            "   modes {:?}",
            modes
                .iter()
                .map(|x| format!("{} {:.3}", x.label, x.natural_frequency))
                .collect::<Vec<_>>()
        );
        let st = m.statics().unwrap();
        println!("   statics F {:?} d {:?}", st.tyre_loads, st.strut_deflections);
        let c = m.comfort(&Road::paper_bumps_low(), 1e-3).unwrap();
        println!("   comfort {:?} {:?}", c.codes(), c.values);
    }
    let q = Model::with(Family::Quarter, &[("b", 100.0)]).unwrap();
    println!(
        "{:?}",
        q.peaks(&Road::paper_bumps_low(), SimOptions::default())
            .unwrap()
            .metrics()
            .collect::<Vec<_>>()
    );
    println!(
        "{:?}",
        q.stochastic(&RandomRoad::class(RoadClass::C, 20.0)).unwrap().metrics().collect::<Vec<_>>()
    );
    let fb = Model::with(Family::Full, &[("k_arb_front", 30000.0), ("b_front", 50.0)]).unwrap();
    println!(
        "{:?}",
        fb.peaks(&Road::paper_bumps_low(), SimOptions::default())
            .unwrap()
            .metrics()
            .collect::<Vec<_>>()
    );
    let s = fb.stochastic(&RandomRoad::class(RoadClass::C, 20.0)).unwrap();
    println!("{:?} {}", s.metrics().collect::<Vec<_>>(), s.frequencies);
}
