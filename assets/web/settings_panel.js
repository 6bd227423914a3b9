// graspscope serve: the display settings panel, built from the one table every caller shares
// (displaySettings() in engine/scene/picture_settings.h: the CLI's flags, Python's keywords and
// the view JSON's keys), so a setting added there appears here with its help.

const skip = new Set(["color"]);  // the colour has its own list, with the fields' names

function hex(rgb) {
  return "#" + rgb.map((c) => Math.round(255 * Math.min(1, Math.max(0, c))).toString(16).padStart(2, "0")).join("");
}

/** Builds the controls into `root`; `onChange(key, value)` gets null for "automatic". */
export function buildSettings(root, table, onChange) {
  const controls = new Map();
  root.replaceChildren();
  for (const row of table.settings) {
    if (row.section === "selection" || skip.has(row.key)) continue;
    const label = document.createElement("label");
    label.title = row.help;
    label.append(row.key.replace(/_/g, " "));
    let input;
    if (row.type === "bool") {
      input = Object.assign(document.createElement("input"), { type: "checkbox" });
      input.addEventListener("change", () => onChange(row.key, input.checked));
    } else if (row.key.endsWith("colormap")) {
      input = document.createElement("select");
      input.append(new Option("default", ""), ...table.colormaps.map((n) => new Option(n, n)));
      input.addEventListener("change", () => onChange(row.key, input.value || null));
    } else if (row.type === "colour") {
      input = Object.assign(document.createElement("input"), { type: "color" });
      input.addEventListener("change", () => {
        const v = input.value;
        onChange(row.key, [1, 3, 5].map((i) => parseInt(v.slice(i, i + 2), 16) / 255));
      });
    } else if (row.type === "range") {
      input = Object.assign(document.createElement("input"), { type: "text", placeholder: "auto (min:max)" });
      input.addEventListener("change", () => {
        const parts = input.value.split(/[:,]/).map(Number);
        onChange(row.key, input.value.trim() === "" ? null : parts.length === 2 ? parts : input.value);
      });
    } else if (row.type === "text") {
      input = Object.assign(document.createElement("input"), { type: "text", placeholder: "default" });
      input.addEventListener("change", () => onChange(row.key, input.value.trim() || null));
    } else {
      input = Object.assign(document.createElement("input"), { type: "number", placeholder: "auto",
                                                              step: row.type.includes("count") ? "1" : "any" });
      input.addEventListener("change", () => onChange(row.key, input.value === "" ? null : Number(input.value)));
    }
    input.id = `setting-${row.key}`;
    label.append(input);
    root.append(label);
    controls.set(row.key, { row, input });
  }
  return {
    /** Shows the values of a flat display object (missing keys: automatic). */
    update(display) {
      for (const [key, { row, input }] of controls) {
        if (document.activeElement === input) continue;
        const v = display[key];
        if (row.type === "bool") input.checked = !!v;
        else if (row.type === "colour") input.value = Array.isArray(v) ? hex(v) : "#1c1c21";
        else if (row.type === "range") input.value = Array.isArray(v) ? `${v[0]}:${v[1]}` : "";
        else input.value = v ?? "";
      }
    },
  };
}
