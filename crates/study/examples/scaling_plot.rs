//! The log-log plot of `bench/scaling.sh`: time per call against the number of joints, ours
//! solid and Pinocchio's dashed, one colour per algorithm.
//! Usage: cargo run -p study --example scaling_plot -- bench/scaling.csv bench/scaling

use plotters::prelude::*;
use std::collections::BTreeMap;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let (csv_path, stem) = (&args[1], &args[2]);
    let mut ours = Series::new();
    let mut pin = Series::new();
    let mut r = csv::Reader::from_path(csv_path)?;
    for rec in r.records() {
        let rec = rec?;
        let (name, n, t) = (
            rec[0].to_string(),
            rec[1].parse::<f64>()?,
            rec[2].parse::<f64>()?,
        );
        ours.entry(name.clone()).or_default().push((n, t));
        if let Ok(p) = rec[3].parse::<f64>() {
            pin.entry(name).or_default().push((n, p));
        }
    }
    study::figures::register_font();
    let png = format!("{stem}.png");
    draw(
        BitMapBackend::new(&png, (1400, 900)).into_drawing_area(),
        &ours,
        &pin,
    )?;
    let svg = format!("{stem}.svg");
    draw(
        SVGBackend::new(&svg, (1400, 900)).into_drawing_area(),
        &ours,
        &pin,
    )?;
    println!("wrote {png} and {svg}");
    Ok(())
}

type Series = BTreeMap<String, Vec<(f64, f64)>>;

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    ours: &Series,
    pin: &Series,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Time per call against joints (log-log): ours solid, Pinocchio dashed",
            ("sans-serif", 26),
        )
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d((5.0f64..80.0).log_scale(), (100.0f64..50_000.0).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("joints n")
        .y_desc("time per call [ns]")
        .label_style(("sans-serif", 18))
        .draw()?;
    for (k, (name, pts)) in ours.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        chart
            .draw_series(LineSeries::new(pts.clone(), color.stroke_width(3)))?
            .label(name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
            });
        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 4, color.filled())))?;
        if let Some(p) = pin.get(name) {
            chart.draw_series(DashedLineSeries::new(
                p.clone(),
                8,
                5,
                color.stroke_width(2),
            ))?;
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    root.present()?;
    Ok(())
}
