-- tierlint's language server in Neovim (0.7+, the built-in client), e.g. in
-- ~/.config/nvim/init.lua. `tierlint` must be on PATH. Inlay hints: Neovim
-- 0.10+ shows them with vim.lsp.inlay_hint.enable(true).
vim.filetype.add({ extension = { frag = "glsl", vert = "glsl", comp = "glsl", glsl = "glsl" } })
vim.api.nvim_create_autocmd("FileType", {
  pattern = "glsl",
  callback = function(args)
    vim.lsp.start({
      name = "tierlint",
      cmd = { "tierlint", "lsp" },
      root_dir = vim.fs.dirname(vim.fs.find({ ".tierlint.json", ".git" }, {
        upward = true, path = vim.fs.dirname(args.file) })[1]),
      -- Optional: the GPUs to show (else the .tierlint.json found upward chooses).
      init_options = { gpus = { "mali-400-mp", "g6x30" } },
    })
  end,
})
