//! What an FMI 3.0 FMU carries besides its model description and binaries:
//! `terminalsAndIcons/terminalsAndIcons.xml` (the shafts' speed and torque grouped into one
//! terminal each, the signal inputs and outputs into one each) and
//! `terminalsAndIcons/icon.png`, drawn here at build time from the model's ports.

use std::fmt::Write as _;

use quick_xml::escape::escape;

use crate::model::{ModelDescription, Variable};
use crate::util::Result;

/// The mechanical ports: (model, terminal, speed variable, torque variable, description).
/// A shaft connects speed and torque together (one side imposes the speed, the other the
/// torque), so a terminal keeps the pair from being connected half.
const SHAFTS: &[(&str, &str, &str, &str, &str)] = &[
    (
        "Clutch",
        "inputShaft",
        "inputSpeed",
        "inputTorque",
        "Input (engine) side",
    ),
    (
        "Clutch",
        "outputShaft",
        "outputSpeed",
        "loadTorque",
        "Output (load) side",
    ),
    (
        "Gearbox",
        "inputShaft",
        "inputSpeed",
        "inputTorque",
        "Input shaft",
    ),
    (
        "Gearbox",
        "outputShaft",
        "outputSpeed",
        "outputTorque",
        "Output shaft",
    ),
];

/// The terminal kind of a rotational shaft (a vendor kind: FMI 3.0 predefines none for it).
const SHAFT_KIND: &str = "_powertrain-fmu.RotationalShaft";

fn variable<'a>(md: &'a ModelDescription, name: &str) -> Result<&'a Variable> {
    md.variables
        .iter()
        .find(|v| v.name() == name)
        .ok_or_else(|| {
            format!(
                "{}: no variable {name} for its shaft terminal",
                md.model_name()
            )
        })
}

/// The shafts of `md`: (terminal, speed, torque, description).
fn shafts(md: &ModelDescription) -> Vec<(&'static str, &'static str, &'static str, &'static str)> {
    SHAFTS
        .iter()
        .filter(|s| s.0 == md.model_name())
        .map(|s| (s.1, s.2, s.3, s.4))
        .collect()
}

/// `terminalsAndIcons.xml` of `md` (schema fmi3TerminalsAndIcons.xsd).
pub fn terminals_and_icons(md: &ModelDescription) -> Result<String> {
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n");
    x.push_str("  <GraphicalRepresentation>\n");
    x.push_str("    <CoordinateSystem x1=\"-100\" y1=\"-100\" x2=\"100\" y2=\"100\" suggestedScalingFactorTo_mm=\"0.1\"/>\n");
    x.push_str("    <Icon x1=\"-100\" y1=\"-100\" x2=\"100\" y2=\"100\"/>\n");
    x.push_str("  </GraphicalRepresentation>\n");
    x.push_str("  <Terminals>\n");
    let shafts = shafts(md);
    let mut in_shaft = Vec::new();
    for (terminal, speed, torque, description) in &shafts {
        let _ = writeln!(
            x,
            "    <Terminal name=\"{terminal}\" matchingRule=\"plug\" terminalKind=\"{SHAFT_KIND}\" description=\"{}\">",
            escape(*description)
        );
        for (member, name) in [("speed", speed), ("torque", torque)] {
            variable(md, name)?;
            let _ = writeln!(
                x,
                "      <TerminalMemberVariable variableName=\"{name}\" memberName=\"{member}\" variableKind=\"signal\"/>"
            );
            in_shaft.push(*name);
        }
        x.push_str("    </Terminal>\n");
    }
    for (causality, terminal, description) in [
        (
            "input",
            "signalInputs",
            "The signal inputs (commands, set points, road)",
        ),
        (
            "output",
            "signalOutputs",
            "The signal outputs (measurements, states, metrics)",
        ),
    ] {
        let members: Vec<&Variable> = md
            .variables
            .iter()
            .filter(|v| v.causality() == causality && !in_shaft.contains(&v.name()))
            .collect();
        if members.is_empty() {
            continue;
        }
        // "bus": connect by member name, any subset (the controller's commands meet the
        // vehicle's inputs of the same names, as the SSP of the closed loop connects them).
        let _ = writeln!(
            x,
            "    <Terminal name=\"{terminal}\" matchingRule=\"bus\" description=\"{description}\">"
        );
        for v in members {
            let _ = writeln!(
                x,
                "      <TerminalMemberVariable variableName=\"{0}\" memberName=\"{0}\" variableKind=\"signal\"/>",
                escape(v.name())
            );
        }
        x.push_str("    </Terminal>\n");
    }
    x.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    Ok(x)
}

/// The icon's edge in pixels (FMI 3.0 recommends at least 100).
const ICON_SIZE: usize = 128;

/// `icon.png` of `md`: a rounded block in a colour derived from the model name, a gear
/// wheel in the middle, a shaft stub on the left and right edges for each mechanical port and
/// a notch per ten signals on the top (inputs) and bottom (outputs) edges.
pub fn icon_png(md: &ModelDescription) -> Result<Vec<u8>> {
    let n = ICON_SIZE;
    let mut rgba = vec![0u8; n * n * 4];
    let hue = md
        .model_name()
        .bytes()
        .fold(0u32, |h, b| h.wrapping_mul(31).wrapping_add(u32::from(b)))
        % 360;
    let fill = hsv(hue as f64, 0.45, 0.85);
    let dark = hsv(hue as f64, 0.6, 0.35);
    let mut put = |x: usize, y: usize, c: [u8; 3]| {
        let i = 4 * (y * n + x);
        rgba[i..i + 4].copy_from_slice(&[c[0], c[1], c[2], 255]);
    };
    let c = (n as f64 - 1.0) / 2.0;
    let (outer, margin, radius) = (n as f64, 14.0, 14.0);
    for y in 0..n {
        for x in 0..n {
            let (fx, fy) = (x as f64, y as f64);
            // Rounded block.
            let dx = (fx - c).abs() - (outer / 2.0 - margin - radius);
            let dy = (fy - c).abs() - (outer / 2.0 - margin - radius);
            let d = dx.max(0.0).hypot(dy.max(0.0)) + dx.max(dy).min(0.0);
            if d <= radius {
                put(x, y, if d > radius - 3.0 { dark } else { fill });
            }
            // Gear wheel: a ring with 12 teeth, and its hub.
            let (rx, ry) = (fx - c, fy - c);
            let r = rx.hypot(ry);
            let teeth = (12.0 * ry.atan2(rx)).cos() > 0.3;
            let rim = if teeth { 30.0 } else { 25.0 };
            if (r <= rim && r >= 14.0) || r <= 6.0 {
                put(x, y, dark);
            }
        }
    }
    // Shaft stubs on the left (inputs) and right (outputs) edges.
    let shafts = shafts(md);
    for (k, _) in shafts.iter().enumerate() {
        let x_range = if k % 2 == 0 {
            0..(margin as usize + 3)
        } else {
            (n - margin as usize - 3)..n
        };
        let row = n / 2;
        for y in row - 5..row + 5 {
            for x in x_range.clone() {
                put(x, y, dark);
            }
        }
    }
    // Signal notches.
    let count = |causality: &str| {
        md.variables
            .iter()
            .filter(|v| v.causality() == causality)
            .count()
    };
    for (y0, signals) in [
        (margin as usize - 8, count("input")),
        (n - margin as usize + 2, count("output")),
    ] {
        let notches = signals.div_ceil(10).min(8);
        for j in 0..notches {
            let x0 = 24 + j * 11;
            for y in y0..y0 + 6 {
                for x in x0..x0 + 6 {
                    put(x, y, dark);
                }
            }
        }
    }
    let mut png_bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut png_bytes, n as u32, n as u32);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .map_err(|e| format!("icon.png: {e}"))?;
        writer
            .write_image_data(&rgba)
            .map_err(|e| format!("icon.png: {e}"))?;
    }
    Ok(png_bytes)
}

fn hsv(h: f64, s: f64, v: f64) -> [u8; 3] {
    let c = v * s;
    let x = c * (1.0 - ((h / 60.0) % 2.0 - 1.0).abs());
    let (r, g, b) = match (h / 60.0) as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = v - c;
    [r, g, b].map(|u| ((u + m) * 255.0).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(name: &str) -> ModelDescription {
        let path = crate::util::project_root()
            .join("modelDescription")
            .join(format!("{name}.xml"));
        ModelDescription::parse_source(&std::fs::read_to_string(path).unwrap())
            .unwrap()
            .0
    }

    #[test]
    fn shafts_pair_speed_and_torque() {
        let xml = terminals_and_icons(&load("Gearbox")).unwrap();
        assert!(xml.contains("<Terminal name=\"inputShaft\""));
        assert!(xml.contains("variableName=\"outputTorque\" memberName=\"torque\""));
        // A shaft member is not repeated among the signals.
        assert_eq!(xml.matches("variableName=\"inputSpeed\"").count(), 1);
    }

    #[test]
    fn the_icon_is_a_png_of_the_recommended_size() {
        let png_bytes = icon_png(&load("Clutch")).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(png_bytes));
        let reader = decoder.read_info().unwrap();
        assert_eq!(reader.info().width as usize, ICON_SIZE);
        const { assert!(ICON_SIZE >= 100) };
    }
}
