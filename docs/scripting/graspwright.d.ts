// The JavaScript API of Graspwright, as `graspwright --offscreen --script F.js` and the GUI's
// scripting see it. Units: metres, radians. Every edit is one undo step and goes through the same
// undo commands as the GUI. The world being edited and the open grasp database are two documents
// with a history each: app.undo() and app.redo() are the world's, app.database.undo() and redo()
// the database's. tests/app/test_script_api.cpp checks that this file and the engine agree.
// Functions throw an Error (with file, line and column where a file is involved) when they fail; an
// uncaught error ends a --script run with exit status 1.

/** The application: files, undo, pictures, exit. */
declare const app: {
    /** The Graspwright version, e.g. "0.1.0". */
    readonly version: string;
    /** The world's file, "" when untitled. */
    readonly fileName: string;
    /** True when the world has unsaved changes (the database's are app.database.dirty). */
    readonly modified: boolean;
    /** Commands on the world's undo stack (done and undone). */
    readonly undoCount: number;
    /** Commands done: undoCount minus those undone. */
    readonly undoIndex: number;
    /** The grasp database open in the browser, null when none is. */
    readonly database: Database | null;
    /**
     * The document Edit > Undo and the History panel act on, as focus decides in the GUI (the
     * Database dock: "database"; elsewhere: "world"). Setting another value throws a RangeError.
     */
    history: "world" | "database";

    /** Opens a world (.gwworld.xml) or a hand (URDF); the document stays as it was on failure. */
    open(path: string): void;
    /**
     * Opens a grasp database (a folder with index.xml, or a .gwdb.xml file) in the browser. On failure
     * it throws an Error "FILE:LINE:COLUMN: sentence" and the database open before stays open.
     */
    openDatabase(path: string): void;
    /** A new, empty database for the hand being edited, written at `path` (a folder or .gwdb.xml). */
    newDatabase(path: string): void;
    /** Replaces the hand (URDF or .gwhand.xml), keeping the objects; one undo step. */
    loadHand(path: string): void;
    /** Adds an object (URDF, mesh or .gwobject.xml); one undo step. */
    loadObject(path: string): void;
    /** Saves the world atomically, to `path` or to the current file. */
    save(path?: string): void;
    /** Undoes the world's last edit; the database's history is app.database.undo(). */
    undo(): void;
    redo(): void;
    /**
     * Writes a PNG of the whole main window, 3D view included, or of one panel ("Joints", "Wrist",
     * "Fingertips", "Grasp", "Object", "History", "Database"), brought to the front first, or of a
     * menu by its object name ("DatabaseMenu"), drawn as it opens.
     */
    screenshot(path: string, panel?: string): void;
    /** View > Fit All: the 3D view frames the hand and the objects. */
    fitView(): void;
    /** Ends the script; the process exits with `code` (default 0). */
    quit(code?: number): void;
    /**
     * Runs the event loop for `ms` milliseconds (0 to 600000), so device samples, timers and queued
     * work arrive; a RangeError "app.wait: ..." outside that.
     */
    wait(ms: number): void;
};

/** One object of a database as `entries()` lists it. */
interface DatabaseEntrySummary {
    name: string;
    family: string;
    /** How many grasps it has. */
    grasps: number;
    /** The kinds of its grasps. */
    types: ("fingertip" | "whole-hand")[];
}

/** A stored grasp: wrist, path and contacts in the object frame; poses as 16 numbers, row by row. */
interface StoredGrasp {
    name: string;
    type: "fingertip" | "whole-hand";
    hand: string;
    wrist: number[];
    preshape: string;
    joints: { [joint: string]: number };
    path: { phase: string; time: number; joints: { [joint: string]: number }; wrist: number[] }[];
    contacts: { finger: string; link: string; point: number[]; normal: number[]; force: number; active: boolean }[];
    algorithm: string;
    parameters: { [name: string]: string };
    quality?: { forceClosure: boolean; epsilonL1: number; volumeL1: number; rank: number };
    validation?: {
        passed: boolean;
        reason: string;
        /** The parametric studies kept with it (docs/study.md): palmOffset in metres, low and high the 95 % interval. */
        studies: { name: string; kind: "grid" | "monte-carlo"; time: string; handFollows: boolean; palmOffset: number;
            count: number; passed: number; low: number; high: number }[];
    };
    provenance: { author: string; time: string; method: string; note: string };
}

/** One object of a database with everything it holds. */
interface DatabaseEntry {
    name: string;
    family: string;
    /** The object's file, relative to the database's folder; "" for a parametric shape. */
    href: string;
    shape: boolean;
    descriptor: number[];
    surface: { friction: number; soft: boolean; stiffness: number; fragile: boolean };
    /** Kilograms, null when not known. */
    mass: number | null;
    grasps: StoredGrasp[];
}

/** An entry found by findSimilar(): why it matched, and what it holds. */
interface SimilarEntry {
    name: string;
    family: string;
    distance: number;
    /** Per descriptor component ("size", "proportions", "d2", "angle", "distance-angle", "surface", "articulation"). */
    components: { [component: string]: number };
    grasps: { name: string; type: string; algorithm: string }[];
}

/** What grasp.transferFrom() did. */
interface TransferReport {
    entry: string;
    /** The principal frame chosen among those the object's symmetry allows: "x+ y+ z+", "x+ z+ y-", ... */
    frame: string;
    /** Metres: how far the carried contacts were from the new surface before they were projected onto it. */
    fit: number;
    /** Along the principal axes, longest first. */
    scale: [number, number, number];
    /** With refinement: whether the refined grasp passed validation, why not, and its epsilon (L1). */
    passed?: boolean;
    reason?: string;
    epsilon?: number;
}

/**
 * The open grasp database (app.database). Every edit is one undo step of the database's own history
 * (undo(), redo() here), the same command the browser pushes; nothing is written until save(). The
 * history outlives the worlds opened meanwhile, goes on in the copy after saveAs(), and starts anew
 * when another database is opened or this one reverted or closed.
 */
interface Database {
    readonly name: string;
    /** Its root file (index.xml of a folder database, or the .gwdb.xml). */
    readonly path: string;
    /** The hand it is for. */
    readonly hand: string;
    /** Entries (objects). */
    readonly size: number;
    /** True when there are unsaved edits: the history is away from where it was last saved. */
    readonly dirty: boolean;
    /** Commands on the database's undo stack (done and undone). */
    readonly undoCount: number;
    /** Commands done: undoCount minus those undone. */
    readonly undoIndex: number;
    /** Undoes the database's last edit (the world's history is app.undo()). */
    undo(): void;
    redo(): void;
    /** Every entry in tree order (reads every subtree). */
    entries(): DatabaseEntrySummary[];
    /** One entry, or null when there is none of that name. */
    entry(name: string): DatabaseEntry | null;
    /** The k (default 5) entries nearest to the object being edited, nearest first. */
    query(k?: number, type?: "fingertip" | "whole-hand"): { name: string; family: string; distance: number }[];
    /**
     * File > Database > Find Similar: the k (default 5) entries most like the object being edited, nearest
     * first, with the distance per descriptor component (they sum to the distance) and their grasps.
     */
    findSimilar(k?: number): SimilarEntry[];
    /**
     * Adds the grasp being edited under the object being edited: to its entry when there is one of
     * that name, else to a new entry of `family`. Returns the entry's name.
     */
    addCurrentGrasp(family?: string): string;
    /**
     * File > Database > Export Grasps: the grasps of `entry` (every entry's when omitted) to `path`
     * in `format` (by the file's extension when omitted; docs/file-formats.md). Returns how many.
     */
    exportGrasps(path: string, format?: "moveit" | "simox" | "dexgraspbench" | "acronym", entry?: string): number;
    /**
     * File > Database > Import Grasps: adds the grasps of `path` to the entries of their objects'
     * names (to `entry` when given), one undo step. Returns how many.
     */
    importGrasps(path: string, format?: "moveit" | "simox" | "dexgraspbench" | "acronym", entry?: string): number;
    /** Expands the browser to an entry and selects it; with a grasp index, loads that grasp as a click does. */
    select(entry: string, grasp?: number): void;
    /** Puts a stored grasp onto the hand with its object in place of the editor's (one undo step). */
    loadGrasp(entry: string, grasp?: number): void;
    rename(from: string, to: string): void;
    remove(name: string): void;
    /** Moves an entry into another leaf, named by its path from leaves(). */
    move(name: string, leaf: number[]): void;
    leaves(): { path: number[]; label: string }[];
    /** Writes the changed files atomically. */
    save(): void;
    /** Writes every entry to a new database at `path` and goes on there. */
    saveAs(path: string): void;
    /** Reads the database again, dropping unsaved edits. */
    revert(): void;
    close(): void;
    /** Memory of subtrees in memory against the budget, in MB; text as the status bar shows it. */
    cache(): { used: number; budget: number; loadedSubtrees: number; evictions: number; text: string };
    /** The cache budget in MB, kept in the settings. */
    setCacheBudget(megabytes: number): void;
}

/** The hand of the open world. */
declare const hand: {
    /** The hand's name from its URDF, "" when no hand is loaded. */
    readonly name: string;
    /** Actuated joints (mimic joints excluded), parents before children, one finger after another. */
    readonly joints: string[];
    /** A joint's value in radians (revolute) or metres (prismatic). Throws RangeError for an unknown name. */
    joint(name: string): number;
    /**
     * Sets a joint, clamped to its limits, as one undo step: the command the joint slider pushes.
     * Throws RangeError for an unknown joint or a value that is not a finite number.
     */
    setJoint(name: string, value: number): void;
    /** The fingers of the hand (from its description, or detected from the URDF). */
    readonly fingers: string[];
    /** The wrist (the hand's base) in "world" (default) or "object" (the first object's frame). */
    wristPose(frame?: "world" | "object"): Pose;
    /** Moves the wrist; keys left out keep their values. One undo step. */
    setWristPose(pose: Partial<Pose>, frame?: "world" | "object"): void;
    /** A finger's contact point in "world" (default) or "palm" coordinates, metres. */
    fingertip(finger: string, frame?: "world" | "palm"): [number, number, number];
    /**
     * Moves a fingertip there by IK, the other fingertips held; one undo step. Returns the residual in
     * metres: 0 when reached, how far it stays away when the target is out of reach.
     */
    setFingertip(finger: string, position: [number, number, number], frame?: "world" | "palm"): number;
    /** Applies a named preshape ("open", "closed", and those of the hand description); one undo step. */
    preshape(name: string): void;
};

/** x, y, z in metres; roll, pitch, yaw in radians (R = Rz(yaw) Ry(pitch) Rx(roll)). */
interface Pose {
    x: number;
    y: number;
    z: number;
    roll: number;
    pitch: number;
    yaw: number;
}

/** The grasp being made. */
declare const grasp: {
    /** "fingertip" (precision) or "whole-hand" (power); setting it is one undo step. */
    type: "fingertip" | "whole-hand";
    /**
     * Moves the wrist so the grasp meets the first object: "cylindrical" (paper eq. 1:
     * C_h = P1/4 + P2/4 + P3/2 on the object's centre, X on its long axis), "spherical" (eq. 2:
     * C_h = (P1 + P2 + P3)/3), or "points": least squares onto `targets`, one world point per finger.
     */
    align(kind: "cylindrical" | "spherical" | "points", targets?: [number, number, number][]): void;
    /**
     * Seeds the grasp from the hand's own template for the first object, as Grasp > New from
     * Template and `graspwright db add` without `--grasp` do: the wrist, the open preshape, the
     * grasp type, the finger path and the contacts; one undo step. Throws an Error
     * "grasp.seedFromTemplate: sentence" when there is no hand or object, or the object is wider
     * than the hand opens, and changes nothing.
     */
    seedFromTemplate(): void;
    /** Appends the hand as it is to the finger path, one second after the last waypoint. */
    recordWaypoint(phase: string): void;
    removeWaypoint(index: number): void;
    waypoints(): { phase: string; time: number }[];
    /** Joint values by name that the finger path passes through at `time` seconds. */
    jointsAt(time: number): { [joint: string]: number };
    /** A finger's desired contact force in newtons, and whether it is active (force controlled). */
    setContact(finger: string, force: number, active?: boolean): void;
    contact(finger: string): { force: number; active: boolean };
    /**
     * Runs the refinement manager now, as Grasp > Refine does (position and force refinement,
     * validation, and the search when validation fails), and applies the result as one undo step.
     * `options.validate` false skips the validation; `options.maxIterations` bounds position
     * refinement. Throws an Error "grasp.refine: sentence" when the grasp cannot be refined.
     */
    refine(options?: { validate?: boolean; maxIterations?: number }): {
        forceClosure: boolean;
        epsilonBefore: number;
        epsilonAfter: number;
        contacts: number;
        /** Each contact's refined normal force (N) and force vector (world frame). */
        forces: { finger: string; normal: number; force: [number, number, number] }[];
        /** Over every direction of gravity it ran in (six, or one with --gravity down); the reason names the direction that failed. */
        validation?: { passed: boolean; reason: string; maxTranslation: number; maxRotation: number; directions: number; directionsHeld: number };
    };
    /**
     * Find Similar's Use Grasp for one stored grasp: grasp `index` (default 0) of database entry
     * `entry` transferred onto the object being edited (principal frames, scaled, contacts
     * projected onto its surface), then refined and validated unless `options.refine` is false;
     * one undo step of the world's history. Throws an Error "grasp.transferFrom: sentence".
     */
    transferFrom(entry: string, index?: number, options?: { refine?: boolean }): TransferReport;
    /**
     * The parametric study of the grasp being edited, as Grasp > Parametric Study runs it
     * (docs/study.md): the paper's grid by default, any grid, or Monte Carlo trials; `follow` makes
     * the hand re-aim at each location, `palmOffset` (mm) studies the grasp with its palm moved back
     * along the approach; `jobs` workers (default 2; the same results for any number). `store`
     * keeps the study with the grasp's validation (one undo step "Store the Study"; a rerun of the
     * same study replaces it), so the database gets it with the grasp; it needs a refined grasp.
     * Throws an Error "grasp.study: sentence" without a hand or object, for a bad grid, or for
     * `store` on a grasp that is not refined as it stands.
     */
    study(options?: {
        grid?: "paper" | { x_cm: number[]; y_cm: number[]; angle_deg: number[]; friction?: number[]; mass?: number[] };
        monteCarlo?: { count: number; seed?: number; sigmaMm?: number; sigmaDeg?: number };
        follow?: boolean;
        palmOffset?: number;
        jobs?: number;
        store?: boolean;
    }): {
        study: string;
        /** Whether the study was kept with the grasp's validation. */
        stored: boolean;
        count: number;
        passed: number;
        /** The success rate and its 95 % Wilson interval. */
        rate: number;
        low: number;
        high: number;
        trials: { offset: [number, number, number]; angle_deg: number; passed: boolean; reason: string; maxTranslation: number }[];
        /** A grid's TABLE I: rows y from the largest, columns x from the smallest. */
        table?: { x_cm: number; y_cm: number; colour: "green" | "yellow" | "red"; failed: number[] }[][];
    };
};

/**
 * The world's first object: its surface and its mass, edited as the Object panel does (one undo step
 * of the world's history each). Without an object every call throws an Error "object.f: the world
 * has no object"; a value out of range throws a RangeError and changes nothing.
 */
declare const object: {
    /** The object's name, "" when the world has none. */
    readonly name: string;
    /** Kilograms, null when the world has no object. */
    readonly mass: number | null;
    /** The surface refinement and validation use: Coulomb friction against the fingers, N/m of a soft surface. */
    surface(): { friction: number; soft: boolean; stiffness: number; fragile: boolean };
    /** Sets the keys given, the others kept; friction ≥ 0, and a soft surface needs a stiffness > 0. */
    setSurface(surface: Partial<{ friction: number; soft: boolean; stiffness: number; fragile: boolean }>): void;
    /** A new mass, the inertia scaled with it and the centre of mass kept; it must be positive. */
    setMass(kilograms: number): void;
};

/** A connected input device as `devices.status(spec)` gives it (docs/devices.md). */
interface DeviceStatus {
    spec: string;
    name: string;
    kind: "six-dof" | "tracker" | "glove";
    status: "closed" | "connecting" | "connected" | "disconnected" | "finished";
    /** The status's sentence: why it is not connected, "end of the recording (41 samples, 0.4 s)", ... */
    message: string;
    /** Samples received so far. */
    samples: number;
    /** The last sample: six-dof x y z rx ry rz (raw), tracker x y z (m) qw qx qy qz, glove one raw value per sensor. */
    values: number[];
    buttons: number;
}

/**
 * The session's input devices, as the Devices panel has them. Each call throws an Error
 * "devices.f: sentence" for a device that is not connected or a value it cannot take.
 */
declare const devices: {
    /** The devices connected, in the order they were. */
    list(): DeviceStatus[];
    /** What looks attached: spacenavd's socket, 3Dconnexion mice and P5 gloves on USB, serial ports. */
    attached(): { spec: string; description: string }[];
    /** Connects "spacenav", "spacenav-hid", "p5", "polhemus:/dev/ttyX", "cyberglove:/dev/ttyX" or "replay:FILE". */
    connect(spec: string): void;
    disconnect(spec: string): void;
    status(spec: string): DeviceStatus;
    /** A tracker drives the wrist while its clutch is held. */
    setClutch(spec: string, held: boolean): void;
    /** What a 6-DOF mouse moves. */
    setTarget(spec: string, target: "wrist" | "camera"): void;
    /** A 6-DOF mouse's sensitivity (1: 10 cm/s at full deflection), dead zone (raw units) and dominant-axis mode. */
    setShaping(spec: string, sensitivity: number, deadZone: number, dominantAxis: boolean): void;
    /** A glove's calibration from its last sample. */
    captureOpen(spec: string): void;
    captureFist(spec: string): void;
    /** Records what the device sends from now on; stopRecording writes it (a .gwrec file, atomically). */
    record(spec: string): void;
    stopRecording(spec: string, file: string): void;
    /** Seconds from a sample's arrival to the scene showing it (or a newer one). */
    latency(): { count: number; median?: number; max?: number };
};

/** What a run left unsaved when it ended without closing (a crash, a kill). */
interface RecoverySession {
    folder: string;
    /** When its edits were last kept (ISO 8601, UTC). */
    written: string;
    /** The world's file ("" for an untitled world), and whether it had unsaved edits. */
    world: string;
    worldModified: boolean;
    /** The database with unsaved edits ("" for none), and how many edits by name it kept. */
    database: string;
    databaseEdits: number;
    /** "the world pen_grasp.gwworld.xml and 5 edits of the database sample, kept at …". */
    description: string;
}

/**
 * The recovery of unsaved edits: every minute, on every tenth edit and on a save, this run's unsaved
 * edits of the world and the database are kept apart from them; the next interactive start offers
 * what a run left. A script (which is asked nothing) restores with it. Each call throws an Error
 * "recovery.f: sentence".
 */
declare const recovery: {
    /** What runs left unsaved, newest first. */
    sessions(): RecoverySession[];
    /** Puts session `index`'s edits back, unsaved, on the files as saved (one undo step each); the session goes. */
    restore(index?: number): void;
    discard(index?: number): void;
    /** Keeps this run's unsaved edits now. */
    write(): void;
    /** This run's folder, and how many states it has kept. */
    folder(): string;
    writes(): number;
    /** Seconds between two keepings (60 by default). */
    setInterval(seconds: number): void;
};

/** log and info go to standard output, warn and error to standard error. */
declare const console: {
    log(...values: unknown[]): void;
    info(...values: unknown[]): void;
    warn(...values: unknown[]): void;
    error(...values: unknown[]): void;
};
