//! The ablation report of an `eval --ablate` folder: the table of ablation.md, one grouped
//! bar chart per metric, and a working report per variant.

use crate::fixtures::ablation_fixture::write_ablation;
use crate::fixtures::report_html::cells_of_table;
use crate::fixtures::run_fixture::temp_dir;
use harnessvln::report::write_report;

#[test]
fn ablation_report_repeats_ablation_md_and_links_each_variant() {
    let tmp = temp_dir("ablation-report");
    let dir = write_ablation(&tmp);
    let out = write_report(&dir).expect("ablation report");
    assert_eq!(out, dir.join("report.html"));
    let html = std::fs::read_to_string(&out).expect("read");

    let md = std::fs::read_to_string(dir.join("ablation.md")).expect("ablation.md");
    let md_rows: Vec<Vec<String>> = md
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect();
    let rows = cells_of_table(&html, "ablation");
    // Two header rows (families, then SR/SPL/OSR), four variants.
    assert_eq!(rows.len(), 2 + 4);
    assert_eq!(rows[0][4..], ["instruction", "objectnav", "all"]);
    for (row, md) in rows[2..].iter().zip(&md_rows) {
        // Variant name, then exactly the ablation.md row, then the all-episodes columns.
        assert_eq!(row[1..1 + md.len()], md[..], "{row:?} vs {md:?}");
    }
    let labels: Vec<&str> = rows[2..].iter().map(|r| r[0].as_str()).collect();
    assert_eq!(labels, ["base", "+Mem", "+Graph", "+Stop (full)"]);
    // The switches matter here: base fails everything, +Mem solves ObjectNav, +Graph the rest.
    assert_eq!(
        rows[2][4..10],
        ["0.0", "0.0", "100.0", "0.0", "0.0", "100.0"]
    );
    assert_eq!(
        rows[3][4..10],
        ["0.0", "0.0", "100.0", "100.0", "75.0", "100.0"]
    );
    assert_eq!(
        rows[4][4..10],
        ["100.0", "75.0", "100.0", "100.0", "75.0", "100.0"]
    );

    for v in ["base", "mem", "mem-graph", "full"] {
        assert!(
            html.contains(&format!("<a href=\"{v}/report.html\">")),
            "no link to {v}"
        );
        assert!(
            dir.join(v).join("report.html").is_file(),
            "{v} report not written"
        );
    }
    for id in ["ablation-sr", "ablation-spl", "ablation-osr"] {
        let chart = &html[html.find(&format!("id=\"{id}\"")).expect(id)..];
        let chart = &chart[..chart.find("</svg>").expect("svg end")];
        // 3 groups (two families and all) x 4 variants.
        assert_eq!(chart.matches("class=\"bar\"").count(), 12, "{id}");
    }
    let _ = std::fs::remove_dir_all(&tmp);
}
