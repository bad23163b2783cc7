use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use ride::models::FullCar;
use ride::spectral::{band::resonances, stochastic_on, PreparedRoad, RandomRoad, RoadClass};
use ride::{Design, DesignBounds, Vehicle};
use std::time::Instant;
fn main() {
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let designs: Vec<Design> = (0..20).map(|_| DesignBounds::default().sample(&mut rng)).collect();
    let road = PreparedRoad::new(&v, &RandomRoad::class(RoadClass::C, 20.0)).unwrap();
    let cars: Vec<FullCar> = designs.iter().map(|d| FullCar::new(&v, d).unwrap()).collect();
    let mut t = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    let mut sink = 0.0;
    let rounds: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(300);
    for _ in 0..rounds {
        let s = Instant::now();
        for d in &designs {
            let c = FullCar::new(&v, d).unwrap();
            sink += c.mechanism.dof() as f64;
        }
        t[0].push(s.elapsed().as_secs_f64() / 20.0 * 1e6);
        let s = Instant::now();
        for c in &cars {
            let f = c.frequency_response().unwrap();
            sink += f.solve_order().1 as f64;
        }
        t[1].push(s.elapsed().as_secs_f64() / 20.0 * 1e6);
        let s = Instant::now();
        for c in &cars {
            sink += resonances::<8>(&c.mechanism).unwrap()[0].0;
        }
        t[2].push(s.elapsed().as_secs_f64() / 20.0 * 1e6);
        let s = Instant::now();
        for c in &cars {
            sink += stochastic_on(&road, c).unwrap().metrics.aw_SA;
        }
        t[3].push(s.elapsed().as_secs_f64() / 20.0 * 1e6);
    }
    for x in &mut t {
        x.sort_by(f64::total_cmp);
    }
    println!("p10 µs: FullCar::new {:.2}  frequency_response {:.2}  resonances {:.2}  stochastic_on {:.2}  ({sink:.0})", t[0][rounds / 10], t[1][rounds / 10], t[2][rounds / 10], t[3][rounds / 10]);
}
#[allow(dead_code)]
fn unused() {}
