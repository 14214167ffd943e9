console.log("before");
app.quit(3);
console.log("after");
