// The grid the model is built on, in LDU, from the view model's "grid": its part family's stud
// pitch, level and standard brick height, and how big its studs are (DUPLO: pitch 40, level 24,
// brick 48; LEGO System: pitch 20, level 8, brick 24). Bricks, studs, the plate and the paths
// are drawn on it, so every family is drawn at its true size.

// The pitch at which the drawing's own sizes (gaps, the gripper, the plate's thickness) were
// chosen; they scale with the grid's pitch.
const REFERENCE_PITCH = 40;

export function gridOf(view) {
  const g = view.grid;
  for (const key of ['pitch_ldu', 'level_ldu', 'brick_ldu', 'stud_radius_ldu', 'stud_height_ldu']) {
    if (!g || !(typeof g[key] === 'number' && g[key] > 0)) throw new Error(`view model: grid.${key} needs a positive number`);
  }
  return {
    family: g.family,
    pitch: g.pitch_ldu,
    half: g.pitch_ldu / 2,
    level: g.level_ldu,
    brick: g.brick_ldu,
    studRadius: g.stud_radius_ldu,
    studHeight: g.stud_height_ldu,
    scale: g.pitch_ldu / REFERENCE_PITCH,
  };
}
