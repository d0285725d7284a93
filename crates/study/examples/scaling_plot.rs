//! The log-log plot of `bench/scaling.sh`: time per call against the number of joints, ours
//! solid and Pinocchio's dashed, one colour per algorithm; on the right, a whole trial's
//! wall time (rows named `trial_*`) against the lines of 10× and 100× real time.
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
        BitMapBackend::new(&png, (2300, 900)).into_drawing_area(),
        &ours,
        &pin,
    )?;
    let svg = format!("{stem}.svg");
    draw(
        SVGBackend::new(&svg, (2300, 900)).into_drawing_area(),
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
    let (left, right) = root.split_horizontally(1350);
    let (calls, trials): (Series, Series) = ours
        .clone()
        .into_iter()
        .partition(|(name, _)| !name.starts_with("trial"));
    algorithms(&left, &calls, pin)?;
    whole_trials(&right, &trials)?;
    root.present()?;
    Ok(())
}

fn algorithms<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    ours: &Series,
    pin: &Series,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let mut chart = log_log(
        root,
        "Time per call against joints (log-log): ours solid, Pinocchio dashed",
        100.0..50_000.0,
        "time per call [ns]",
    )?;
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
    legend(&mut chart)
}

/// A whole trial's wall time [ms] against n, with the simulated time's 10× and 100× lines.
fn whole_trials<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    trials: &Series,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    // The rows' simulated time, from their names: trial_13s_… → 13 s.
    let simulated = |name: &str| -> f64 {
        name.split('_')
            .find_map(|p| p.strip_suffix('s').and_then(|x| x.parse().ok()))
            .unwrap_or(13.0)
    };
    let mut chart = log_log(
        root,
        "A whole trial (log-log)",
        10.0..20_000.0,
        "wall time per trial [ms]",
    )?;
    for (k, (name, pts)) in trials.iter().enumerate() {
        let color = Palette99::pick(k + 10).to_rgba();
        let ms: Vec<(f64, f64)> = pts.iter().map(|&(n, ns)| (n, ns * 1e-6)).collect();
        chart
            .draw_series(LineSeries::new(ms.clone(), color.stroke_width(3)))?
            .label(name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
            });
        chart.draw_series(ms.iter().map(|p| Circle::new(*p, 4, color.filled())))?;
        let t = simulated(name) * 1e3;
        for (factor, style) in [(10.0, BLACK.mix(0.5)), (100.0, RED.mix(0.6))] {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(5.0, t / factor), (80.0, t / factor)],
                    8,
                    5,
                    style.stroke_width(2),
                ))?
                .label(format!("{factor}× real time"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], style.stroke_width(2))
                });
        }
    }
    legend(&mut chart)
}

type LogLog<'a, DB> = ChartContext<'a, DB, Cartesian2d<LogCoord<f64>, LogCoord<f64>>>;

/// A log-log chart over 5–80 joints and `y`.
fn log_log<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    y: std::ops::Range<f64>,
    y_desc: &str,
) -> Result<LogLog<'a, DB>, Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 26))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d((5.0f64..80.0).log_scale(), y.log_scale())?;
    chart
        .configure_mesh()
        .x_desc("joints n")
        .y_desc(y_desc)
        .label_style(("sans-serif", 18))
        .draw()?;
    Ok(chart)
}

/// The series' legend, upper left.
fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut LogLog<'a, DB>,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    Ok(())
}
