# app/: command line and the case assembly (composition root). Filled in by the app work.
