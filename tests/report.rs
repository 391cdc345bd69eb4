use planmae::report::*;
use quick_xml::events::Event;
use std::collections::HashMap;

#[derive(Debug)]
struct Element {
    name: String,
    attrs: HashMap<String, String>,
}

/// Parses `text` as XML, failing the test on any well-formedness error, and returns its
/// elements in document order plus the unescaped text nodes.
fn parse_xml(text: &str) -> (Vec<Element>, Vec<String>) {
    let mut reader = quick_xml::Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut elements = Vec::new();
    let mut texts = Vec::new();
    let mut depth = 0i64;
    let mut roots = 0;
    loop {
        let ev = reader
            .read_event()
            .unwrap_or_else(|e| panic!("not well-formed at {}: {e}", reader.buffer_position()));
        match ev {
            Event::Eof => break,
            Event::Start(ref e) | Event::Empty(ref e) => {
                if depth == 0 {
                    roots += 1;
                }
                let mut attrs = HashMap::new();
                for a in e.attributes() {
                    let a = a.expect("bad attribute");
                    let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                    let value = a
                        .unescape_value()
                        .expect("bad attribute value")
                        .into_owned();
                    assert!(
                        attrs.insert(key.clone(), value).is_none(),
                        "duplicate attribute {key}"
                    );
                }
                elements.push(Element {
                    name: String::from_utf8(e.name().as_ref().to_vec()).unwrap(),
                    attrs,
                });
                if matches!(ev, Event::Start(_)) {
                    depth += 1;
                }
            }
            Event::End(_) => {
                depth -= 1;
                assert!(depth >= 0, "unbalanced end tag");
            }
            Event::Text(t) => texts.push(t.unescape().expect("bad entity").into_owned()),
            _ => {}
        }
    }
    assert_eq!(depth, 0, "unclosed elements");
    assert_eq!(roots, 1, "exactly one root element");
    (elements, texts)
}

fn with_class<'a>(els: &'a [Element], class: &str) -> Vec<&'a Element> {
    els.iter()
        .filter(|e| {
            e.attrs
                .get("class")
                .is_some_and(|c| c.split_whitespace().any(|t| t == class))
        })
        .collect()
}

fn line(points: &[(f32, f32)]) -> Vec<[f32; 2]> {
    points.iter().map(|&(x, y)| [x, y]).collect()
}

fn straight(x0: f32, x1: f32, y: f32, n: usize) -> Vec<[f32; 2]> {
    (0..n)
        .map(|i| [x0 + (x1 - x0) * i as f32 / (n - 1) as f32, y])
        .collect()
}

fn sample_scene() -> ScenePicture {
    let car = |x: f32, y: f32, h: f32| BoxShape {
        x,
        y,
        heading: h,
        length: 4.6,
        width: 1.9,
    };
    ScenePicture {
        title: "scene 42 <&> \"quoted\"".into(),
        lanes: vec![
            straight(-40.0, 80.0, 0.0, 25),
            straight(-40.0, 80.0, 3.6, 25),
            straight(-40.0, 80.0, -3.6, 25),
        ],
        // A red light ahead on the ego's lane's continuation, green on the left.
        signals: vec![
            (straight(50.0, 60.0, 0.0, 5), 3),
            (straight(50.0, 60.0, 3.6, 5), 1),
        ],
        route: straight(0.0, 70.0, 0.0, 15),
        agents: vec![
            car(15.0, 3.6, 0.0),
            car(-12.0, -3.6, 0.05),
            car(30.0, 0.0, 0.0),
        ],
        agent_histories: vec![
            straight(5.0, 15.0, 3.6, 10),
            straight(-20.0, -12.0, -3.6, 10),
        ],
        predictions: vec![
            straight(15.0, 45.0, 3.6, 10),
            line(&[(15.0, 3.6), (30.0, 4.5), (42.0, 7.0)]),
        ],
        ego: car(0.0, 0.0, 0.0),
        ego_history: straight(-20.0, 0.0, 0.0, 21),
        ego_future: line(&[
            (0.0, 0.0),
            (12.0, 0.2),
            (24.0, 0.8),
            (35.0, 2.0),
            (45.0, 3.4),
        ]),
        plans: vec![
            (
                line(&[
                    (0.0, 0.0),
                    (12.0, 0.1),
                    (25.0, 0.6),
                    (36.0, 1.8),
                    (46.0, 3.2),
                ]),
                0.62,
            ),
            (straight(0.0, 50.0, 0.0, 10), 0.25),
            (
                line(&[(0.0, 0.0), (10.0, -0.2), (20.0, -0.8), (28.0, -1.5)]),
                0.13,
            ),
        ],
        driven: None,
        notes: vec![
            "minADE 0.53 m, minFDE 0.79 m".into(),
            "collision: no".into(),
        ],
    }
}

fn sample_recon() -> ReconPicture {
    let car = |x: f32, y: f32| BoxShape {
        x,
        y,
        heading: 0.0,
        length: 4.6,
        width: 1.9,
    };
    ReconPicture {
        title: "recon 7".into(),
        lanes_visible: vec![
            straight(-40.0, 60.0, 3.6, 20),
            straight(-40.0, 0.0, -3.6, 10),
        ],
        lanes_masked_truth: vec![straight(0.0, 60.0, -3.6, 10)],
        lanes_reconstructed: vec![line(&[(0.0, -3.5), (30.0, -3.8), (60.0, -3.4)])],
        tracks_visible: vec![straight(5.0, 10.0, 3.6, 5), straight(-20.0, -16.0, -3.6, 5)],
        tracks_masked_truth: vec![
            straight(10.0, 15.0, 3.6, 5),
            straight(-16.0, -12.0, -3.6, 5),
        ],
        tracks_reconstructed: vec![
            straight(10.0, 15.5, 3.7, 5),
            straight(-16.0, -12.5, -3.5, 5),
        ],
        route_visible: straight(0.0, 20.0, 0.0, 5),
        route_truth: straight(20.0, 45.0, 0.0, 5),
        route_predicted: line(&[(20.0, 0.0), (32.0, 0.3), (44.0, 0.9)]),
        ego_head: straight(-20.0, -10.0, 0.0, 6),
        ego_tail_truth: straight(-10.0, 0.0, 0.0, 6),
        ego_tail_predicted: line(&[(-10.0, 0.0), (-5.0, 0.15), (0.0, 0.1)]),
        ego: car(0.0, 0.0),
        agents: vec![car(15.0, 3.6), car(-12.0, -3.6)],
    }
}

/// Set PLANMAE_SAVE_SVG=DIR to keep the sample pictures for a look.
fn maybe_save(name: &str, svg: &str) {
    if let Some(dir) = std::env::var_os("PLANMAE_SAVE_SVG") {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(std::path::Path::new(&dir).join(name), svg).unwrap();
    }
}

fn report(name: &str, pred: Option<(f64, f64)>, plan: [f64; 4], coll: f64) -> EvalReport {
    let planning = PlanningMetrics {
        min_ade: plan[0],
        min_fde: plan[1],
        top_ade: plan[2],
        top_fde: plan[3],
        ..Default::default()
    };
    let prediction = pred.map(|(a, f)| PredictionMetrics {
        min_ade: a,
        min_fde: f,
    });
    let mut horizons = std::collections::BTreeMap::new();
    for s in 1..=5 {
        let k = s as f64 / 5.0;
        let scaled = PlanningMetrics {
            min_ade: plan[0] * k,
            min_fde: plan[1] * k,
            top_ade: plan[2] * k,
            top_fde: plan[3] * k,
            ..Default::default()
        };
        horizons.insert(
            format!("{s}s"),
            HorizonMetrics {
                planning: scaled,
                prediction: prediction.map(|p| PredictionMetrics {
                    min_ade: p.min_ade * k,
                    min_fde: p.min_fde * k,
                }),
                collision_rate: Some(coll * k),
                logged_collision_rate: None,
            },
        );
    }
    EvalReport {
        name: name.into(),
        checkpoint: format!("runs/{name}/checkpoints/best.safetensors"),
        data: "data/nuplan-mini".into(),
        split: "test".into(),
        num_scenes: 123,
        planning,
        prediction,
        collision_rate: coll,
        collision_rate_smoothed_heading: None,
        logged_collision_rate: Some(0.05),
        comfort: None,
        ego_motion: None,
        by_group: Vec::new(),
        horizons,
        scenes_per_s: Some(100.0),
        latency_ms: Some(Latency {
            median: 20.0,
            p90: 25.0,
        }),
        selection: None,
    }
}

/// The paper's Table 1, whose bold cells are known.
fn paper_table1() -> Vec<EvalReport> {
    vec![
        report("Vanilla IL", None, [1.933, 3.886, 1.933, 3.886], 0.127),
        report(
            "GameFormer",
            Some((0.933, 1.770)),
            [0.884, 1.262, 3.418, 6.992],
            0.116,
        ),
        report(
            "PlanTF",
            Some((0.961, 1.848)),
            [0.574, 0.804, 1.174, 2.906],
            0.121,
        ),
        report(
            "Plan-MAE",
            Some((0.964, 1.817)),
            [0.534, 0.792, 1.027, 2.578],
            0.112,
        ),
    ]
}

/// Splits a markdown table row on its unescaped pipes.
fn md_cells(row: &str) -> Vec<String> {
    let inner = row
        .trim()
        .strip_prefix('|')
        .and_then(|r| r.strip_suffix('|'))
        .expect("row must start and end with |");
    let mut cells = vec![String::new()];
    let mut chars = inner.chars();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                cells.last_mut().unwrap().push(c);
                if let Some(n) = chars.next() {
                    cells.last_mut().unwrap().push(n);
                }
            }
            '|' => cells.push(String::new()),
            c => cells.last_mut().unwrap().push(c),
        }
    }
    cells.into_iter().map(|c| c.trim().to_string()).collect()
}

fn md_rows(table: &str) -> Vec<Vec<String>> {
    table
        .lines()
        .filter(|l| l.trim_start().starts_with('|'))
        .map(md_cells)
        .collect()
}

#[test]
fn table1_bolds_the_paper_cells() {
    let rows = md_rows(&table1_markdown(&paper_table1()));
    assert_eq!(
        rows.len(),
        2 + 4,
        "header, separator and one row per report"
    );
    for r in &rows {
        assert_eq!(
            r.len(),
            8,
            "Method, 2 prediction, 4 planning, collision: {r:?}"
        );
    }
    let bold: Vec<Vec<bool>> = rows[2..]
        .iter()
        .map(|r| r[1..].iter().map(|c| c.starts_with("**")).collect())
        .collect();
    assert_eq!(bold[0], [false; 7], "Vanilla IL is best at nothing");
    assert_eq!(
        bold[1],
        [true, true, false, false, false, false, false],
        "GameFormer has the best prediction"
    );
    assert_eq!(bold[2], [false; 7]);
    assert_eq!(
        bold[3],
        [false, false, true, true, true, true, true],
        "Plan-MAE has the best planning and collision"
    );
    assert_eq!(rows[2][1], "-");
    assert_eq!(rows[2][2], "-");
    assert_eq!(rows[5][3], "**0.534**");
    assert_eq!(rows[5][7], "**0.112**");
}

#[test]
fn ties_bold_every_tied_row_and_a_lone_row_is_not_bold() {
    let a = report("a", Some((1.0, 2.0)), [0.5, 0.8, 1.0, 2.5], 0.1);
    let b = report("b", Some((1.0, 2.1)), [0.5, 0.9, 1.1, 2.4], 0.1);
    let rows = md_rows(&table1_markdown(&[a.clone(), b]));
    assert_eq!(rows[2][1], "**1.000**");
    assert_eq!(rows[3][1], "**1.000**");
    assert_eq!(rows[2][3], "**0.500**");
    assert_eq!(rows[3][3], "**0.500**");
    assert_eq!(rows[3][4], "0.900");
    assert_eq!(rows[3][6], "**2.400**");
    assert_eq!(rows[2][6], "2.500");
    let lone = md_rows(&table1_markdown(&[a]));
    assert!(lone[2].iter().all(|c| !c.contains("**")), "{:?}", lone[2]);
}

#[test]
fn table2_has_planning_columns_and_escapes_pipes() {
    let mut reports = paper_table1();
    reports[0].name = "w/o MRR | MTR".into();
    let rows = md_rows(&table2_markdown(&reports));
    assert_eq!(rows[0], ["Variant", "minADE", "minFDE", "topADE", "topFDE"]);
    for r in &rows {
        assert_eq!(r.len(), 5, "{r:?}");
    }
    assert_eq!(rows[2][0], "w/o MRR \\| MTR");
    assert_eq!(
        rows[5][1..],
        ["**0.534**", "**0.792**", "**1.027**", "**2.578**"]
    );
}

#[test]
fn html_tables_are_well_formed_with_bold_and_dashes() {
    let reports = paper_table1();
    let t1 = table1_html(&reports);
    let (els, texts) = parse_xml(&t1);
    assert_eq!(els.iter().filter(|e| e.name == "tr").count(), 2 + 4);
    assert_eq!(els.iter().filter(|e| e.name == "b").count(), 2 + 5);
    assert_eq!(texts.iter().filter(|t| t.as_str() == "-").count(), 2);
    let (els, _) = parse_xml(&table2_html(&reports));
    assert_eq!(els.iter().filter(|e| e.name == "td").count(), 4 * 4);
    let (els, _) = parse_xml(&horizon_table_html(&reports[3]));
    assert_eq!(els.iter().filter(|e| e.name == "tr").count(), 1 + 5);
}

#[test]
fn horizon_table_lists_each_horizon_in_order() {
    let r = report("Plan-MAE", None, [0.5, 1.0, 1.5, 2.0], 0.1);
    let rows = md_rows(&horizon_table_markdown(&r));
    let keys: Vec<&str> = rows[2..].iter().map(|r| r[0].as_str()).collect();
    assert_eq!(keys, ["1s", "2s", "3s", "4s", "5s"]);
    assert!(rows.iter().all(|r| r.len() == 8));
    assert_eq!(rows[2][1], "0.100");
    assert_eq!(rows[6][4], "2.000");
    assert_eq!(rows[6][5], "-", "no prediction head");
}

#[test]
fn scene_svg_has_every_part() {
    let p = sample_scene();
    let svg = render_scene(&p, &View::default());
    maybe_save("scene.svg", &svg);
    let (els, texts) = parse_xml(&svg);
    assert_eq!(els[0].name, "svg");
    assert_eq!(with_class(&els, "plan").len(), p.plans.len());
    assert!(with_class(&els, "plan")
        .iter()
        .all(|e| e.name == "polyline"));
    assert_eq!(with_class(&els, "lane").len(), 3);
    assert_eq!(with_class(&els, "signal").len(), 2);
    assert!(texts.iter().any(|t| t == "signal: stop"));
    assert!(texts.iter().any(|t| t == "signal: go"));
    assert!(
        !texts.iter().any(|t| t == "signal: caution"),
        "no caution light drawn"
    );
    assert_eq!(with_class(&els, "route").len(), 1);
    assert_eq!(with_class(&els, "agent").len(), 3);
    assert_eq!(with_class(&els, "agent-history").len(), 2);
    assert_eq!(with_class(&els, "prediction").len(), 2);
    assert_eq!(with_class(&els, "ego").len(), 1);
    assert_eq!(with_class(&els, "ego-marker").len(), 1);
    assert_eq!(with_class(&els, "ego-history").len(), 1);
    assert_eq!(with_class(&els, "ego-future").len(), 1);
    assert_eq!(with_class(&els, "legend").len(), 1);
    assert_eq!(with_class(&els, "scale-bar").len(), 1);
    assert!(texts.iter().any(|t| t.ends_with(" m")), "scale bar label");
    assert!(texts.iter().any(|t| t == "minADE 0.53 m, minFDE 0.79 m"));
    for prob in ["0.62", "0.25", "0.13"] {
        assert!(texts.iter().any(|t| t == prob), "probability label {prob}");
    }

    let best = with_class(&els, "best");
    assert_eq!(best.len(), 1);
    let width = |e: &Element| e.attrs["stroke-width"].parse::<f32>().unwrap();
    let first_points = |e: &Element| e.attrs["points"].split(' ').count();
    assert_eq!(
        first_points(best[0]),
        p.plans[0].0.len(),
        "the 0.62 plan is the best"
    );
    for e in with_class(&els, "plan") {
        if !e.attrs["class"].contains("best") {
            assert!(width(e) < width(best[0]));
        }
    }

    let clip = els
        .iter()
        .find(|e| e.name == "clipPath")
        .expect("a clip path");
    let scene = with_class(&els, "scene");
    assert_eq!(
        scene[0].attrs["clip-path"],
        format!("url(#{})", clip.attrs["id"])
    );
}

/// A planner that drives another mode than the most probable (`--select risk`, the default):
/// that one is the thick plan.
#[test]
fn the_driven_plan_is_drawn_thickest() {
    let mut p = sample_scene();
    p.driven = Some(1);
    let (els, _) = parse_xml(&render_scene(&p, &View::default()));
    let best = with_class(&els, "best");
    assert_eq!(best.len(), 1);
    assert_eq!(
        best[0].attrs["points"].split(' ').count(),
        p.plans[1].0.len(),
        "the 0.25 plan (10 points) is the driven one"
    );
}

#[test]
fn scene_titles_are_escaped() {
    let p = sample_scene();
    let svg = render_scene(&p, &View::default());
    assert!(!svg.contains("<&>"));
    assert!(svg.contains("&lt;&amp;&gt;"));
    let (els, texts) = parse_xml(&svg);
    assert!(
        texts.iter().any(|t| t == "scene 42 <&> \"quoted\""),
        "{texts:?}"
    );
    assert_eq!(with_class(&els, "title").len(), 1);
    assert_eq!(xml_escape("a\u{1}b'"), "a\u{FFFD}b&#39;");
}

#[test]
fn fixed_span_puts_far_points_outside_the_clip() {
    let mut p = sample_scene();
    p.plans = vec![(straight(0.0, 500.0, 0.0, 3), 1.0)];
    let fit = render_scene(
        &p,
        &View {
            width_px: 400,
            height_px: 400,
            span_m: None,
        },
    );
    let fixed = render_scene(
        &p,
        &View {
            width_px: 400,
            height_px: 400,
            span_m: Some(50.0),
        },
    );
    let top_of_plan = |svg: &str| {
        let (els, _) = parse_xml(svg);
        let pts = &with_class(&els, "plan")[0].attrs["points"];
        pts.split(' ')
            .map(|xy| xy.split(',').nth(1).unwrap().parse::<f32>().unwrap())
            .fold(f32::INFINITY, f32::min)
    };
    assert!(
        top_of_plan(&fit) >= 0.0,
        "an auto-fitted view keeps the plan in the picture"
    );
    assert!(
        top_of_plan(&fixed) < -1000.0,
        "a 50 m view leaves a 500 m plan to the clip"
    );
}

#[test]
fn plans_without_points_are_not_drawn_and_nan_points_are_dropped() {
    let mut p = sample_scene();
    p.plans = vec![
        (vec![], 0.9),
        (vec![[0.0, 0.0], [f32::NAN, 1.0], [10.0, 0.0]], 0.1),
    ];
    let svg = render_scene(&p, &View::default());
    let (els, _) = parse_xml(&svg);
    let plans = with_class(&els, "plan");
    assert_eq!(plans.len(), 1);
    assert_eq!(plans[0].attrs["points"].split(' ').count(), 2);
    assert!(!svg.contains("NaN"));
}

#[test]
fn recon_svg_has_every_part() {
    let p = sample_recon();
    let svg = render_recon(
        &p,
        &View {
            width_px: 700,
            height_px: 700,
            span_m: None,
        },
    );
    maybe_save("recon.svg", &svg);
    let (els, _) = parse_xml(&svg);
    for (class, n) in [
        ("lane-visible", 2),
        ("lane-truth", 1),
        ("lane-recon", 1),
        ("track-visible", 2),
        ("track-truth", 2),
        ("track-recon", 2),
        ("route-visible", 1),
        ("route-truth", 1),
        ("route-recon", 1),
        ("ego-head", 1),
        ("ego-tail-truth", 1),
        ("ego-tail-recon", 1),
        ("ego", 1),
        ("agent", 2),
        ("legend", 1),
    ] {
        assert_eq!(with_class(&els, class).len(), n, "{class}");
    }
    for e in ["lane-truth", "track-truth", "route-truth", "ego-tail-truth"]
        .iter()
        .flat_map(|c| with_class(&els, c))
    {
        assert_eq!(e.attrs["stroke"], "#000000", "masked truth is black");
        assert!(
            e.attrs.contains_key("stroke-dasharray"),
            "masked truth is dashed"
        );
    }
    assert!(with_class(&els, "lane-visible")
        .iter()
        .all(|e| !e.attrs.contains_key("stroke-dasharray")));
    let colour = |c: &str| with_class(&els, c)[0].attrs["stroke"].clone();
    assert_eq!(
        colour("ego"),
        colour("ego-tail-recon"),
        "ego box and ego tail share magenta"
    );
    assert_ne!(colour("track-recon"), colour("lane-recon"));
}

#[test]
fn line_chart_draws_one_polyline_per_series() {
    let series = vec![
        (
            "MRR".to_string(),
            vec![
                (0.1, 0.56),
                (0.3, 0.545),
                (0.5, 0.534),
                (0.7, 0.541),
                (0.9, 0.56),
            ],
        ),
        (
            "MTR <b>".to_string(),
            vec![(0.1, 0.55), (0.5, 0.534), (0.9, 0.57)],
        ),
    ];
    let svg = line_chart(
        "Planning minADE vs mask ratio",
        "mask ratio",
        "minADE (m)",
        &series,
        false,
    );
    maybe_save("chart.svg", &svg);
    let (els, texts) = parse_xml(&svg);
    let lines = with_class(&els, "series");
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[1].attrs["data-series"], "MTR <b>");
    assert_eq!(lines[0].attrs["points"].split(' ').count(), 5);
    assert_eq!(with_class(&els, "marker").len(), 8);
    assert!(texts.iter().any(|t| t == "mask ratio"));
    assert!(texts.iter().any(|t| t == "MTR <b>"), "legend label");
    let ticks = with_class(&els, "x-ticks");
    assert_eq!(ticks.len(), 1);

    let log = line_chart(
        "log",
        "step",
        "loss",
        &[("loss".into(), vec![(0.0, 10.0), (1.0, 0.01), (2.0, -1.0)])],
        true,
    );
    let (els, texts) = parse_xml(&log);
    assert_eq!(
        with_class(&els, "series")[0].attrs["points"]
            .split(' ')
            .count(),
        2,
        "a log axis drops y <= 0"
    );
    for t in ["0.01", "0.1", "1", "10"] {
        assert!(texts.iter().any(|x| x == t), "decade tick {t} in {texts:?}");
    }

    let empty = line_chart("nothing", "x", "y", &[], false);
    let (els, _) = parse_xml(&empty);
    assert_eq!(with_class(&els, "no-data").len(), 1);
}

const METRICS: &str = r#"{"kind":"train","step":10,"epoch":0,"loss":3.0,"mtr":1.0,"mrr":1.5,"lr":0.001,"grad_norm":2.0,"samples_per_s":50.0}
{"kind":"train","step":20,"epoch":0,"loss":2.0,"mtr":0.7,"mrr":1.1,"etr":0.2,"lr":0.001,"grad_norm":1.5,"samples_per_s":52.0}

{"kind":"val","step":20,"epoch":0,"loss":2.5,"mtr":0.9,"mrr":1.3,"samples":64}
{"kind":"train","step":30,"epoch":1,"loss":1.5,"mtr":0.5,"mrr":0.8,"etr":0.15,"lr":0.0005,"grad_norm":1.0,"samples_per_s":51.0}
{"kind":"train","step":40,"ep"#;

#[test]
fn loss_curves_have_one_series_per_loss_field() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("metrics.jsonl");
    std::fs::write(&path, METRICS).unwrap();
    let fields = loss_series(&path).unwrap();
    let names: Vec<&str> = fields.iter().map(|f| f.field.as_str()).collect();
    assert_eq!(names, ["loss", "mtr", "mrr", "etr"]);
    assert_eq!(fields[0].train, [(10.0, 3.0), (20.0, 2.0), (30.0, 1.5)]);
    assert_eq!(fields[0].val, [(20.0, 2.5)]);
    assert!(fields[3].val.is_empty());

    let svg = loss_curves_svg(&path).unwrap();
    maybe_save("losses.svg", &svg);
    let (els, _) = parse_xml(&svg);
    let series = with_class(&els, "series");
    let labels: Vec<&str> = series
        .iter()
        .map(|e| e.attrs["data-series"].as_str())
        .collect();
    assert_eq!(
        labels,
        [
            "loss (train)",
            "loss (val)",
            "mtr (train)",
            "mtr (val)",
            "mrr (train)",
            "mrr (val)",
            "etr (train)"
        ]
    );
    for e in &series {
        assert_eq!(
            e.attrs.contains_key("stroke-dasharray"),
            e.attrs["data-series"].ends_with("(val)")
        );
    }
    assert_eq!(
        series[0].attrs["stroke"], series[1].attrs["stroke"],
        "train and val of a loss share a colour"
    );

    std::fs::write(&path, "{\"kind\":\"train\",\"step\":1,\"loss\":1.0}\nnot json\n{\"kind\":\"train\",\"step\":2,\"loss\":0.5}\n").unwrap();
    let err = loss_series(&path).unwrap_err().to_string();
    assert!(
        err.contains(":2:"),
        "a bad line in the middle is reported with its number: {err}"
    );
}

/// serde_json parses floats to within an ulp, not exactly, so a round trip is compared this way.
fn assert_json_close(a: &serde_json::Value, b: &serde_json::Value, at: &str) {
    use serde_json::Value::*;
    match (a, b) {
        (Number(x), Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                "{at}: {x} != {y}"
            );
        }
        (Object(x), Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{at}"
            );
            for (k, v) in x {
                assert_json_close(v, &y[k], &format!("{at}.{k}"));
            }
        }
        (Array(x), Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}");
            for (i, (u, v)) in x.iter().zip(y).enumerate() {
                assert_json_close(u, v, &format!("{at}[{i}]"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

#[test]
fn write_report_writes_three_files_and_inlines_the_pictures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("eval");
    let mut r = report("Vanilla IL", None, [1.933, 3.886, 1.933, 3.886], 0.127);
    let part = |g: &str, n: usize, ade: f64| GroupPart {
        group: g.into(),
        scenes: n,
        planning: PlanningMetrics {
            min_ade: ade,
            min_fde: 2.0 * ade,
            top_ade: ade,
            top_fde: 2.0 * ade,
            ..Default::default()
        },
    };
    r.by_group = vec![part("monaco-s6", 100, 2.5), part("sjtu-s6", 23, 0.75)];
    let scene = render_scene(&sample_scene(), &View::default());
    let recon = render_recon(&sample_recon(), &View::default());
    let pictures = vec![
        ("Scene 42: plans & truth".to_string(), scene.clone()),
        ("Reconstruction".to_string(), recon),
    ];
    write_report(&out, &r, &pictures).unwrap();

    let back = EvalReport::load(&out.join("report.json")).unwrap();
    assert_json_close(
        &serde_json::to_value(&back).unwrap(),
        &serde_json::to_value(&r).unwrap(),
        "",
    );

    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    maybe_save("report.md", &md);
    assert!(md.contains("Vanilla IL"));
    assert!(md.contains("data/nuplan-mini"));
    assert!(md.contains("123"));
    assert!(
        md.contains("PlanTF"),
        "the note on how minADE/minFDE differ from PlanTF's"
    );
    let t1 = md_rows(
        md.split("## Prediction and planning")
            .nth(1)
            .unwrap()
            .split("##")
            .next()
            .unwrap(),
    );
    assert_eq!(t1.len(), 3);
    assert_eq!(t1[2][1], "-");
    assert!(md.contains("| 5s |"));
    assert!(
        md.contains("scene group monaco-s6: 100 scenes: planning minADE 2.500")
            && md.contains("scene group sjtu-s6: 23 scenes"),
        "one line a scene group"
    );

    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let (els, texts) = parse_xml(&html);
    assert_eq!(els.iter().filter(|e| e.name == "svg").count(), 2);
    assert_eq!(els.iter().filter(|e| e.name == "figure").count(), 2);
    assert!(texts.iter().any(|t| t == "Scene 42: plans & truth"));
    assert!(
        html.contains(scene.trim()),
        "the scene SVG is embedded verbatim"
    );
    let figures: Vec<_> = std::fs::read_dir(out.join("figures")).unwrap().collect();
    assert_eq!(figures.len(), 2);
    let leftovers: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");

    // Rewriting the report with other pictures leaves no stale ones; a user's file stays.
    std::fs::write(out.join("figures").join("notes.txt"), "mine").unwrap();
    write_report(&out, &r, &[("Another scene".to_string(), scene.clone())]).unwrap();
    let mut names: Vec<String> = std::fs::read_dir(out.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["00-another-scene.svg", "notes.txt"]);
}

#[test]
fn write_comparison_writes_both_tables_and_warns_on_mixed_data() {
    let dir = tempfile::tempdir().unwrap();
    let mut reports = paper_table1();
    write_comparison(dir.path(), &reports, "Baselines <test>").unwrap();
    let md = std::fs::read_to_string(dir.path().join("comparison.md")).unwrap();
    maybe_save("comparison.md", &md);
    assert!(
        md.starts_with("# Baselines \\<test>"),
        "markdown would take <test> for a tag"
    );
    assert!(!md.contains("Warning"));
    let section = |h: &str| {
        md.split(h)
            .nth(1)
            .unwrap()
            .split("\n## ")
            .next()
            .unwrap()
            .to_string()
    };
    let t1 = md_rows(&section("## Table 1"));
    assert_eq!(t1.len(), 2 + 4);
    assert!(t1.iter().all(|r| r.len() == 8));
    let t2 = md_rows(&section("## Table 2"));
    assert_eq!(t2.len(), 2 + 4);
    assert!(t2.iter().all(|r| r.len() == 5));
    assert_eq!(t2[5][0], "Plan-MAE");
    let runs = md_rows(&section("## Runs"));
    assert_eq!(runs.len(), 2 + 4);
    let html = std::fs::read_to_string(dir.path().join("comparison.html")).unwrap();
    let (els, texts) = parse_xml(&html);
    assert_eq!(els.iter().filter(|e| e.name == "table").count(), 3);
    assert!(texts.iter().any(|t| t == "Baselines <test>"));

    reports[1].split = "val".into();
    write_comparison(dir.path(), &reports, "mixed").unwrap();
    let md = std::fs::read_to_string(dir.path().join("comparison.md")).unwrap();
    assert!(md.contains("Warning"));
}

#[test]
fn a_report_with_null_metrics_loads_and_prints_nan() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("report.json");
    let json = r#"{"name":"empty","checkpoint":"c","data":"d","split":"test","num_scenes":0,
        "planning":{"minADE":null,"minFDE":null,"topADE":null,"topFDE":null},"prediction":null,
        "collision_rate":null,"logged_collision_rate":null,"horizons":{},"scenes_per_s":null,"latency_ms":null}"#;
    std::fs::write(&path, json).unwrap();
    let r = EvalReport::load(&path).unwrap();
    assert!(r.planning.min_ade.is_nan() && r.collision_rate.is_nan());
    let other = report("other", None, [0.5, 0.8, 1.0, 2.0], 0.1);
    let rows = md_rows(&table1_markdown(&[r, other]));
    assert_eq!(rows[2][3], "NaN");
    assert_eq!(
        rows[3][3], "**0.500**",
        "NaN does not take part in the minimum"
    );

    std::fs::write(&path, r#"{"name":"x","planning":{}}"#).unwrap();
    let err = format!("{:#}", EvalReport::load(&path).unwrap_err());
    assert!(err.contains("report.json"), "{err}");
}
