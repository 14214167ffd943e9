// A kept session discarded; a session killed with nothing unsaved is none.
const s = recovery.sessions();
console.log("BEFORE " + s.length + " " + s[0].worldModified + " " + s[0].database);
recovery.discard(0);
console.log("AFTER " + recovery.sessions().length);
let error = "";
try { recovery.restore(0); } catch (e) { error = e.message; }
console.log("ERROR " + error);
