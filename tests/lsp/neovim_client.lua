-- Neovim's built-in LSP client (0.7+) attached to `tierlint lsp` on one shader,
-- headless: waits for the diagnostics, requests hover, code lenses and inlay
-- hints (0.7 has no inlay-hint client, so the request goes out raw), and writes
-- what came back as JSON for tests/lsp/test_lsp_neovim.py to check.
--   TIERLINT=... SHADER=... OUT=... GPUS=a,b HOVER_PATTERN=... \
--     nvim --headless --clean -n -u NONE -c 'luafile neovim_client.lua'
local tierlint = os.getenv("TIERLINT")
local shader = os.getenv("SHADER")
local out_path = os.getenv("OUT")
local hover_pattern = os.getenv("HOVER_PATTERN") or "main"
local gpus = vim.split(os.getenv("GPUS") or "", ",", { trimempty = true })
local timeout_ms = 60000

local result = { diagnostics = nil, errors = {} }
local function finish()
  local f = assert(io.open(out_path, "w"))
  f:write(vim.fn.json_encode(result))
  f:close()
  vim.cmd("qa!")
end

vim.cmd("edit " .. vim.fn.fnameescape(shader))
local buf = vim.api.nvim_get_current_buf()
local client_id = vim.lsp.start_client({
  name = "tierlint",
  cmd = { tierlint, "lsp" },
  root_dir = vim.fn.fnamemodify(shader, ":p:h"),
  init_options = { gpus = gpus },
  handlers = {
    ["textDocument/publishDiagnostics"] = function(err, params, ctx, config)
      result.diagnostics = params.diagnostics
      vim.lsp.diagnostic.on_publish_diagnostics(err, params, ctx, config)
    end,
  },
})
if not client_id then
  table.insert(result.errors, "the client did not start")
  return finish()
end
vim.lsp.buf_attach_client(buf, client_id)
if not vim.wait(timeout_ms, function() return result.diagnostics ~= nil end, 50) then
  table.insert(result.errors, "no diagnostics within " .. timeout_ms .. " ms")
  return finish()
end
result.nvim_diagnostics = vim.diagnostic.get(buf)

local hover_line = 0
for i, line in ipairs(vim.api.nvim_buf_get_lines(buf, 0, -1, false)) do
  if line:find(hover_pattern, 1, true) then
    hover_line = i - 1
    break
  end
end
local uri = vim.uri_from_bufnr(buf)
local function request(method, params)
  local replies, err = vim.lsp.buf_request_sync(buf, method, params, timeout_ms)
  if not replies then
    table.insert(result.errors, method .. ": " .. tostring(err))
    return nil
  end
  local reply = replies[client_id] or {}
  if reply.err or reply.error then
    table.insert(result.errors, method .. ": " .. vim.inspect(reply.err or reply.error))
  end
  return reply.result
end
result.hover_line = hover_line
result.hover = request("textDocument/hover", {
  textDocument = { uri = uri }, position = { line = hover_line, character = 0 } })
result.code_lens = request("textDocument/codeLens", { textDocument = { uri = uri } })
local last = vim.api.nvim_buf_line_count(buf)
result.inlay_hints = request("textDocument/inlayHint", {
  textDocument = { uri = uri },
  range = { start = { line = 0, character = 0 }, ["end"] = { line = last, character = 0 } } })
vim.lsp.stop_client(client_id)
vim.wait(5000, function() return vim.lsp.client_is_stopped(client_id) end, 50)
finish()
